sketchstage_test(game_tests
  SOURCES
    replay_determinism_test.cpp
    verify_test.cpp
    verify_corpus_test.cpp
    window_notices_test.cpp
    junit_report_test.cpp
    headless_replay_test.cpp
    studio/studio_session_test.cpp
    unfinished_sessions_test.cpp
    studio/studio_start_test.cpp
    studio/studio_posturing_test.cpp
    gesture_drawing_test.cpp
    presentation/presentation_session_test.cpp
    presentation/presentation_operators_test.cpp
    session_input_test.cpp
    file_kind_test.cpp
    presentation/scene_command_test.cpp
    commands/script_command_test.cpp
    presentation/present_command_test.cpp
    presentation/site_command_test.cpp
    presentation/presentation_design_test.cpp
    presentation/presentation_design_save_test.cpp
    save_reload_property_test.cpp
  LIBS sketchstage_game nlohmann_json::nlohmann_json)
add_subdirectory(presentation/scene)

add_executable(game_window_tests window_replay_test.cpp window_playback_test.cpp)
target_link_libraries(game_window_tests PRIVATE sketchstage_game)
sketchstage_window_test(game_window_tests game window)

add_executable(draw_live_tests draw/draw_live_test.cpp)
target_link_libraries(draw_live_tests PRIVATE sketchstage_session)
target_compile_definitions(draw_live_tests PRIVATE SKETCHSTAGE_BINARY="$<TARGET_FILE:sketchstage>")
add_dependencies(draw_live_tests sketchstage)
sketchstage_window_test(draw_live_tests game window)

# The command line as a user meets it: exit codes and the messages that name the fault.
set(cli $<TARGET_FILE:sketchstage>)
set(demo ${CMAKE_SOURCE_DIR}/assets/scripts/demo.txt)
set(cli_dir ${CMAKE_CURRENT_BINARY_DIR}/cli)
file(MAKE_DIRECTORY ${cli_dir})
file(WRITE ${cli_dir}/bad_script.txt "at 1 pen down 10 10\nat 2 pen wobble 3 3\n")
add_test(NAME cli_record_demo COMMAND ${cli} record --script ${demo} --out ${cli_dir}/demo.ssrec)
set_tests_properties(cli_record_demo PROPERTIES FIXTURES_SETUP demo_journal
                     PASS_REGULAR_EXPRESSION "recorded 525 ticks")
add_test(NAME cli_verify_demo COMMAND ${cli} verify ${cli_dir}/demo.ssrec)
set_tests_properties(cli_verify_demo PROPERTIES FIXTURES_REQUIRED demo_journal
                     PASS_REGULAR_EXPRESSION "verified 525 ticks, final hash [0-9a-f]+")
add_test(NAME cli_hash_agrees_for_script_and_journal
         COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DSCRIPT=${demo} -DJOURNAL=${cli_dir}/demo.ssrec
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_hash_streams.cmake)
set_tests_properties(cli_hash_agrees_for_script_and_journal PROPERTIES FIXTURES_REQUIRED demo_journal)
add_test(NAME cli_record_names_the_bad_line COMMAND ${cli} record --script ${cli_dir}/bad_script.txt --out ${cli_dir}/bad.ssrec)
set_tests_properties(cli_record_names_the_bad_line PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_record_message COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DSCRIPT=${cli_dir}/bad_script.txt
         -DOUT=${cli_dir}/bad.ssrec -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_record_error.cmake)
add_test(NAME cli_verify_a_script_is_refused COMMAND ${cli} verify ${demo})
set_tests_properties(cli_verify_a_script_is_refused PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_replay_bad_size COMMAND ${cli} replay ${demo} --headless --size 12by7)
set_tests_properties(cli_replay_bad_size PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_help COMMAND ${cli} --help)
set_tests_properties(cli_help PROPERTIES PASS_REGULAR_EXPRESSION "verify")
add_test(NAME cli_draw_without_display COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DOUT=${cli_dir}/nodisplay.ssrec
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_draw_without_display.cmake)

# Errors a person can act on: each kind of input the command line reads, walked over a table of
# bad inputs the test writes; every message names the file, the place and the fault.
foreach(kind scripts journals contour_documents gesture_sets scenes hid_captures)
  add_test(NAME cli_error_messages_${kind}
           COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DKIND=${kind} -DDIR=${cli_dir}/errors/${kind} -DASSETS=${CMAKE_SOURCE_DIR}/assets
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_error_messages.cmake)
endforeach()

# Scenes: the summary of the shipped demo site, a refused file's one-line message, a rendered frame.
add_test(NAME cli_verify_corpus
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:sketchstage> -DSCRIPT=${demo} -DDIR=${cli_dir}/corpus
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_verify_corpus.cmake)
add_test(NAME cli_record_signalled_leaves_nothing COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/record_signal_test.sh $<TARGET_FILE:sketchstage>)
# Under a memory limit, which the sanitizers' shadow memory would not fit.
if(CMAKE_BUILD_TYPE STREQUAL "Release")
  add_test(NAME cli_malicious_line_refused_in_bounds COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bounded_reading_test.sh $<TARGET_FILE:sketchstage>)
endif()
add_test(NAME cli_verify_loads_few_libraries
         COMMAND ${CMAKE_COMMAND} -DCLI=$<TARGET_FILE:sketchstage> -DDIR=${cli_dir}/few_libraries
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_few_libraries.cmake)

set(demo_site ${CMAKE_SOURCE_DIR}/assets/scenes/demo_site.gltf)
file(WRITE ${cli_dir}/cyclic.gltf "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"children\":[1]},{\"children\":[0]}]}")
add_test(NAME cli_scene_check_demo_site COMMAND ${cli} scene check ${demo_site})
set_tests_properties(cli_scene_check_demo_site PROPERTIES
                     PASS_REGULAR_EXPRESSION "29 nodes, 16 buildings, 8 scenery, 4 cameras, 1 light \\(sun from the file\\), [0-9]+ triangles")
add_test(NAME cli_scene_check_refuses_a_cycle COMMAND ${cli} scene check ${cli_dir}/cyclic.gltf)
set_tests_properties(cli_scene_check_refuses_a_cycle PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_scene_check_names_the_fault COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DSCENE=${cli_dir}/cyclic.gltf
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_scene_error.cmake)
add_test(NAME cli_scene_render_writes_a_png COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DSCENE=${demo_site} -DDIR=${cli_dir}
         -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_scene_render.cmake)
add_test(NAME cli_scene_render_bad_size COMMAND ${cli} scene render ${demo_site} --out ${cli_dir}/bad.png --size 3x)
set_tests_properties(cli_scene_render_bad_size PROPERTIES WILL_FAIL TRUE)
# A scene without cameras (most real files) is framed: summarised, rendered by number and by name.
set(no_camera_scene "{\"asset\":{\"version\":\"2.0\"},\"scenes\":[{\"nodes\":[0]}],\"nodes\":[{\"name\":\"kiosk\",\"mesh\":0}],\"meshes\":[{\"primitives\":[{\"attributes\":{\"POSITION\":0},\"indices\":1}]}],\"accessors\":[{\"bufferView\":0,\"componentType\":5126,\"count\":4,\"type\":\"VEC3\",\"min\":[0,0,0],\"max\":[4,6,4]},{\"bufferView\":1,\"componentType\":5123,\"count\":12,\"type\":\"SCALAR\"}],\"bufferViews\":[{\"buffer\":0,\"byteOffset\":0,\"byteLength\":48},{\"buffer\":0,\"byteOffset\":48,\"byteLength\":24}],\"buffers\":[{\"byteLength\":72,\"uri\":\"data:application/octet-stream;base64,AAAAAAAAAAAAAAAAAACAQAAAAAAAAAAAAAAAAAAAAAAAAIBAAAAAAAAAwEAAAAAAAAACAAEAAAABAAMAAAADAAIAAQACAAMA\"}]}")
file(WRITE ${cli_dir}/no_camera.gltf "${no_camera_scene}")
add_test(NAME cli_scene_check_frames_a_scene_without_cameras COMMAND ${cli} scene check ${cli_dir}/no_camera.gltf)
set_tests_properties(cli_scene_check_frames_a_scene_without_cameras PROPERTIES
                     PASS_REGULAR_EXPRESSION "0 cameras \\(5 viewpoints framed: overview, front, right, back, left\\)")
add_test(NAME cli_render_a_scene_without_cameras COMMAND ${cli} render ${cli_dir}/no_camera.gltf --out ${cli_dir}/no_camera.png --size 96x54)
set_tests_properties(cli_render_a_scene_without_cameras PROPERTIES PASS_REGULAR_EXPRESSION "viewpoint 0 'overview' rendered 96x54")
add_test(NAME cli_render_a_framed_viewpoint_by_name
         COMMAND ${cli} render ${cli_dir}/no_camera.gltf --viewpoint back --out ${cli_dir}/no_camera_back.png --size 96x54)
set_tests_properties(cli_render_a_framed_viewpoint_by_name PROPERTIES PASS_REGULAR_EXPRESSION "viewpoint 3 'back' rendered")
add_test(NAME cli_render_the_demo_site_framed COMMAND ${cli} render ${demo_site} --viewpoint auto --out ${cli_dir}/auto.png --size 96x54)
set_tests_properties(cli_render_the_demo_site_framed PROPERTIES PASS_REGULAR_EXPRESSION "viewpoint 0 'overview' rendered")
# The drawing styles; an unknown one is refused by name.
add_test(NAME cli_render_in_the_sketch_style COMMAND ${cli} render ${demo_site} --style sketch --out ${cli_dir}/sketch.png --size 96x54)
set_tests_properties(cli_render_in_the_sketch_style PROPERTIES PASS_REGULAR_EXPRESSION "viewpoint 0 'entrance' rendered 96x54")
add_test(NAME cli_render_refuses_an_unknown_style COMMAND ${cli} render ${demo_site} --style watercolour --out ${cli_dir}/x.png)
set_tests_properties(cli_render_refuses_an_unknown_style PROPERTIES PASS_REGULAR_EXPRESSION "--style: watercolour not in \\{shaded,outlined,sketch\\}")
# Shadow studies: the sun where it stands at a date and time; refused at night, or with no place.
add_test(NAME cli_render_places_the_sun
         COMMAND ${cli} render ${demo_site} --viewpoint back --sun 2026-06-21T15:00 --lat 48.85 --lon 2.35 --tz 2
                 --out ${cli_dir}/sun.png --size 96x54)
set_tests_properties(cli_render_places_the_sun PROPERTIES
                     PASS_REGULAR_EXPRESSION "the sun at 2026-06-21T15:00: azimuth 2[0-9][0-9]\\.[0-9][0-9] degrees from north, elevation [3-6][0-9]\\.")
add_test(NAME cli_render_refuses_a_sun_below_the_horizon
         COMMAND ${cli} render ${demo_site} --sun 2026-12-21T22:00 --lat 48.85 --lon 2.35 --out ${cli_dir}/night.png)
set_tests_properties(cli_render_refuses_a_sun_below_the_horizon PROPERTIES
                     PASS_REGULAR_EXPRESSION "--sun 2026-12-21T22:00: the sun is down then \\([0-9.]+ degrees below the horizon\\)")
string(REPLACE "\"scenes\":[{\"nodes\":[0]}]" "\"scenes\":[{\"nodes\":[0],\"extras\":{\"sketchstage\":{\"site\":{\"latitude\":48.85,\"longitude\":2.35,\"time\":\"2026-06-21T23:30\"}}}}]"
       night_scene "${no_camera_scene}")
file(WRITE ${cli_dir}/night.gltf "${night_scene}")
add_test(NAME cli_render_a_sites_own_night COMMAND ${cli} render ${cli_dir}/night.gltf --out ${cli_dir}/night_site.png --size 96x54)
set_tests_properties(cli_render_a_sites_own_night PROPERTIES
                     PASS_REGULAR_EXPRESSION "the sun at 2026-06-21T23:30: azimuth [0-9.]+ degrees from north, elevation -[0-9.]+")
add_test(NAME cli_render_asks_where_the_site_is COMMAND ${cli} render ${demo_site} --sun 2026-06-21T15:00 --out ${cli_dir}/where.png)
set_tests_properties(cli_render_asks_where_the_site_is PROPERTIES PASS_REGULAR_EXPRESSION "give --lat and --lon")
add_test(NAME cli_render_names_the_viewpoints_it_has COMMAND ${cli} render ${demo_site} --viewpoint nowhere --out ${cli_dir}/nowhere.png)
set_tests_properties(cli_render_names_the_viewpoints_it_has PROPERTIES
                     PASS_REGULAR_EXPRESSION "--viewpoint nowhere: the scene has 4 viewpoints \\(0 to 3, a name, or auto\\)")

set(studio_script ${CMAKE_SOURCE_DIR}/assets/scripts/studio_animal.txt)
add_test(NAME cli_studio_saves_and_exports
         COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DSCRIPT=${studio_script} -DDIR=${cli_dir}/studio
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_studio_outputs.cmake)

# Scripted studio sessions play in a window as scripted presentations do; with no display they
# play off-screen, and say so.
add_test(NAME cli_studio_script_without_a_display
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY ${cli} studio --script ${studio_script} --save ${cli_dir}/no_display.json)
set_tests_properties(cli_studio_script_without_a_display PROPERTIES
                     PASS_REGULAR_EXPRESSION "studio: no window \\(.*\\), playing off-screen as with --headless")

add_executable(gestures_draw_live_tests gestures_draw_live_test.cpp)
target_link_libraries(gestures_draw_live_tests PRIVATE sketchstage_systems)
target_compile_definitions(gestures_draw_live_tests PRIVATE SKETCHSTAGE_BINARY="$<TARGET_FILE:sketchstage>")
add_dependencies(gestures_draw_live_tests sketchstage)
sketchstage_window_test(gestures_draw_live_tests game window)

add_executable(studio_window_tests studio/studio_window_test.cpp)
target_link_libraries(studio_window_tests PRIVATE sketchstage_game)
target_compile_definitions(studio_window_tests PRIVATE SKETCHSTAGE_BINARY="$<TARGET_FILE:sketchstage>")
add_dependencies(studio_window_tests sketchstage)
sketchstage_window_test(studio_window_tests game window)

add_executable(present_window_tests presentation/present_window_test.cpp)
target_link_libraries(present_window_tests PRIVATE sketchstage_game)
target_compile_definitions(present_window_tests PRIVATE SKETCHSTAGE_BINARY="$<TARGET_FILE:sketchstage>")
add_dependencies(present_window_tests sketchstage)
sketchstage_window_test(present_window_tests game window)

add_executable(live_loop_window_tests live_loop_window_test.cpp)
target_link_libraries(live_loop_window_tests PRIVATE sketchstage_game)
target_compile_definitions(live_loop_window_tests PRIVATE SKETCHSTAGE_BINARY="$<TARGET_FILE:sketchstage>")
add_dependencies(live_loop_window_tests sketchstage)
sketchstage_window_test(live_loop_window_tests game window)
set_tests_properties(live_loop_window_tests PROPERTIES TIMEOUT 300)

# Gesture sets from the command line: train, classify, a bad line named, eval on the development data.
set(down "{\"gesture\":\"down\",\"points\":[[0,0,0],[1,30,30],[0,60,60],[1,90,90]]}")
set(right "{\"gesture\":\"right\",\"points\":[[0,0,0],[30,1,30],[60,0,60],[90,1,90]]}")
file(WRITE ${cli_dir}/strokes.jsonl "${down}\n${right}\n${down}\n${right}\n")
file(WRITE ${cli_dir}/to_classify.jsonl "{\"points\":[[5,5,0],[5,40,20],[6,80,40]]}\n")
file(WRITE ${cli_dir}/bad_strokes.jsonl "${down}\n{\"gesture\":\"right\",\"points\":[[0,0,0],[30,1]]}\n")
add_test(NAME cli_gestures_train COMMAND ${cli} gestures train --data ${cli_dir}/strokes.jsonl --out ${cli_dir}/set.json)
set_tests_properties(cli_gestures_train PROPERTIES FIXTURES_SETUP gesture_set
                     PASS_REGULAR_EXPRESSION "trained 2 classes from 4 strokes")
add_test(NAME cli_gestures_classify COMMAND ${cli} gestures classify --set ${cli_dir}/set.json --stroke ${cli_dir}/to_classify.jsonl)
set_tests_properties(cli_gestures_classify PROPERTIES FIXTURES_REQUIRED gesture_set
                     PASS_REGULAR_EXPRESSION "\"gesture\":\"down\"")
add_test(NAME cli_gestures_names_the_bad_line COMMAND ${CMAKE_COMMAND} -DCLI=${cli} -DDATA=${cli_dir}/bad_strokes.jsonl
         -DOUT=${cli_dir}/bad_set.json -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_gestures_error.cmake)
if(EXISTS ${CMAKE_SOURCE_DIR}/../shared/data/gestures)
  add_test(NAME cli_gestures_eval_json COMMAND ${cli} gestures eval --data ${CMAKE_SOURCE_DIR}/../shared/data/gestures
           --k 3 --splits 2 --recognizer combined --json)
  set_tests_properties(cli_gestures_eval_json PROPERTIES
                       PASS_REGULAR_EXPRESSION "\"accuracy\":0\\.99[0-9]*.*\"k\":3.*\"recognizer\":\"combined\".*\"rejected\":0")
endif()

# HID captures: a made-up pen-as-mouse tablet (report 9: buttons, X/Y 0..32767, pressure 0..1023),
# one pen report and one of an undescribed ID; a bad line named; a real recording when ../shared is there.
set(pen_descriptor "62 05 01 09 02 a1 01 85 09 09 01 a1 00 05 09 19 01 29 03 15 00 25 01 95 03 75 01 81 02 95 05 81 01 05 01 09 30 09 31 26 ff 7f 95 02 75 10 81 02 05 0d 09 30 26 ff 03 95 01 75 10 81 02 c0 c0")
file(WRITE ${cli_dir}/pen.hid "N: made-up tablet\nI: 3 1234 5678\nR: ${pen_descriptor}\nE: 000001.500000 8 09 01 ff 3f ff 7f ff 01\nE: 000001.504000 2 05 00\n")
file(WRITE ${cli_dir}/bad_pen.hid "N: made-up tablet\nR: ${pen_descriptor}\nE: 000001.500000 8 09 01 ff\n")
add_test(NAME cli_hid_decode_json COMMAND ${cli} hid decode ${cli_dir}/pen.hid --json)
set_tests_properties(cli_hid_decode_json PROPERTIES PASS_REGULAR_EXPRESSION
  "\\{\"t\":1\\.500000,\"pen\":true,\"report_id\":9,\"x\":0\\.499985,\"y\":1\\.000000,\"pressure\":0\\.499511,\"tip\":true,\"barrel\":false,\"barrel2\":false,\"eraser\":false,\"in_range\":true\\}\n\\{\"t\":1\\.504000,\"pen\":false,\"why\":\"unknown id\",\"bytes\":2,\"report_id\":5\\}")
add_test(NAME cli_hid_decode_text COMMAND ${cli} hid decode ${cli_dir}/pen.hid)
set_tests_properties(cli_hid_decode_text PROPERTIES PASS_REGULAR_EXPRESSION
  "1\\.504000 unknown report ID \\(2 bytes, id 5\\)\npen\\.hid: 2 reports: 1 pen, 1 with an unknown report ID; pen found\n$")
# A report skipped as faulty makes the exit status 3; a capture of pen reports only, 0.
add_test(NAME cli_hid_decode_skipped_exit COMMAND ${cli} hid decode ${cli_dir}/pen.hid)
set_tests_properties(cli_hid_decode_skipped_exit PROPERTIES WILL_FAIL TRUE)
file(WRITE ${cli_dir}/pen_only.hid "N: made-up tablet\nI: 3 256c 006d\nR: ${pen_descriptor}\nE: 000001.500000 8 09 01 ff 3f ff 7f ff 01\n")
add_test(NAME cli_hid_decode_clean_exit COMMAND ${cli} hid decode ${cli_dir}/pen_only.hid)
# A Huion's row needs its firmware string, which a capture does not hold: --firmware gives it.
add_test(NAME cli_hid_decode_firmware COMMAND ${cli} hid decode ${cli_dir}/pen_only.hid --json --firmware HUION_T194_190307)
set_tests_properties(cli_hid_decode_firmware PROPERTIES PASS_REGULAR_EXPRESSION
  "pen_only\\.hid: 1 report: 1 pen; pen found; device table row 256c:\\* firmware HUION_\\* \\(Huion")
add_test(NAME cli_hid_decode_names_the_bad_line COMMAND ${cli} hid decode ${cli_dir}/bad_pen.hid)
set_tests_properties(cli_hid_decode_names_the_bad_line PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_hid_decode_message COMMAND ${cli} hid decode ${cli_dir}/bad_pen.hid)
set_tests_properties(cli_hid_decode_message PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_pen\\.hid:3: the stated length is 8 bytes but 3 follow")
# Devices: this machine may have none, and `hid list` says so with exit 0; capture names what is wrong.
add_test(NAME cli_hid_list COMMAND ${cli} hid list)
set_tests_properties(cli_hid_list PROPERTIES PASS_REGULAR_EXPRESSION "no HID devices found|[0-9]+ HID devices, [0-9]+ with a pen")
add_test(NAME cli_hid_capture_bad_index COMMAND ${cli} hid capture --device 9999 --out ${cli_dir}/none.hid --seconds 1)
set_tests_properties(cli_hid_capture_bad_index PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_hid_capture_index_message COMMAND ${cli} hid capture --device 9999 --out ${cli_dir}/none.hid --seconds 1)
set_tests_properties(cli_hid_capture_index_message PROPERTIES PASS_REGULAR_EXPRESSION "no HID device 9999 \\(`sketchstage hid list` shows [0-9]+\\)")
add_test(NAME cli_hid_capture_missing_node_message COMMAND ${cli} hid capture --device /dev/hidraw987 --out ${cli_dir}/none.hid)
set_tests_properties(cli_hid_capture_missing_node_message PROPERTIES PASS_REGULAR_EXPRESSION "cannot open /dev/hidraw987: no such device")
add_test(NAME cli_hid_capture_bad_id_message COMMAND ${cli} hid capture --device /dev/sda --out ${cli_dir}/none.hid)
set_tests_properties(cli_hid_capture_bad_id_message PROPERTIES PASS_REGULAR_EXPRESSION "neither an index from `sketchstage hid list` nor a /dev/hidrawN path")
# A capture drives a session: record it into a journal, which verifies; hash reads the capture as it is.
file(WRITE ${cli_dir}/stroke.hid "N: made-up tablet\nI: 3 1234 5678\nR: ${pen_descriptor}\nE: 000000.100000 8 09 01 00 40 00 40 00 02\nE: 000000.120000 8 09 01 00 48 00 40 00 03\nE: 000000.140000 8 09 00 00 50 00 40 00 00\n")
add_test(NAME cli_record_hid COMMAND ${cli} record --hid ${cli_dir}/stroke.hid --out ${cli_dir}/stroke.ssrec --area 0,0,1,1 --softness 0.3)
set_tests_properties(cli_record_hid PROPERTIES FIXTURES_SETUP hid_journal
                     PASS_REGULAR_EXPRESSION "recorded 15 ticks \\(4 events from 3 pen reports of 3\\)")
add_test(NAME cli_verify_hid_journal COMMAND ${cli} verify ${cli_dir}/stroke.ssrec)
set_tests_properties(cli_verify_hid_journal PROPERTIES FIXTURES_REQUIRED hid_journal PASS_REGULAR_EXPRESSION "verified 15 ticks")
add_test(NAME cli_hash_hid COMMAND ${cli} hash ${cli_dir}/stroke.hid --every 100)
set_tests_properties(cli_hash_hid PROPERTIES PASS_REGULAR_EXPRESSION "^0 [0-9a-f]+\n14 [0-9a-f]+\n$")
add_test(NAME cli_record_hid_bad_area COMMAND ${cli} record --hid ${cli_dir}/stroke.hid --out ${cli_dir}/bad_area.ssrec --area 0,0,1)
set_tests_properties(cli_record_hid_bad_area PROPERTIES WILL_FAIL TRUE)
add_test(NAME cli_record_hid_refuses_a_script COMMAND ${cli} record --hid ${demo} --out ${cli_dir}/not_hid.ssrec)
set_tests_properties(cli_record_hid_refuses_a_script PROPERTIES PASS_REGULAR_EXPRESSION "demo\\.txt:[0-9]+: not a pen capture")
if(EXISTS ${CMAKE_SOURCE_DIR}/../shared/data/hid/devices)
  add_test(NAME cli_hid_decode_hs610_vendor_mode
           COMMAND ${cli} hid decode ${CMAKE_SOURCE_DIR}/../shared/data/hid/devices/uclogic_v2_Huion_HS610_if0.hid --json)
  set_tests_properties(cli_hid_decode_hs610_vendor_mode PROPERTIES PASS_REGULAR_EXPRESSION
    "^\\{\"t\":31\\.575968,\"pen\":true,\"report_id\":8,\"x\":0\\.420453,\"y\":0\\.453165,.*\"tilt_x\":-42\\.00,\"tilt_y\":-18\\.00\\}.*uclogic_v2_Huion_HS610_if0\\.hid: 9155 reports: 9155 pen; pen found, UC-Logic v2 mode")
endif()

# A scripted presentation of the demo site: recorded, verified, its deformations saved and opened again.
set(present_dir ${cli_dir}/present)
file(MAKE_DIRECTORY ${present_dir})
file(COPY ${CMAKE_SOURCE_DIR}/assets/scenes/demo_site.gltf ${CMAKE_SOURCE_DIR}/assets/scenes/demo_site.bin DESTINATION ${present_dir})
add_test(NAME cli_present_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${present_dir}/talk.ssrec ${present_dir}/presented.gltf
         ${present_dir}/design.ssrec ${present_dir}/designed.glb
         ${present_dir}/frames)
set_tests_properties(cli_present_clean PROPERTIES FIXTURES_SETUP presentation_clean)
add_test(NAME cli_present_script
         COMMAND ${cli} present ${present_dir}/demo_site.gltf --script ${CMAKE_SOURCE_DIR}/assets/scripts/presentation_walkthrough.txt
                 --headless --record ${present_dir}/talk.ssrec --save ${present_dir}/presented.gltf
                 --frames ${present_dir}/frames --every 270 --size 320x180)
set_tests_properties(cli_present_script PROPERTIES FIXTURES_SETUP presentation FIXTURES_REQUIRED presentation_clean
                     PASS_REGULAR_EXPRESSION "present: 1081 of 1081 ticks headless.*wrote 5 frames to ")
add_test(NAME cli_present_frames_are_pngs_of_the_size
         COMMAND ${CMAKE_COMMAND} -DFRAME=${present_dir}/frames/frame_000540.png -DWIDTH=320 -DHEIGHT=180
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_png_size.cmake)
set_tests_properties(cli_present_frames_are_pngs_of_the_size PROPERTIES FIXTURES_REQUIRED presentation)
add_test(NAME cli_present_headless_needs_a_script COMMAND ${cli} present ${present_dir}/demo_site.gltf --headless)
set_tests_properties(cli_present_headless_needs_a_script PROPERTIES PASS_REGULAR_EXPRESSION "--headless needs --script S or --recover JOURNAL")
add_test(NAME cli_present_verifies COMMAND ${cli} verify ${present_dir}/talk.ssrec)
set_tests_properties(cli_present_verifies PROPERTIES FIXTURES_REQUIRED presentation PASS_REGULAR_EXPRESSION "verified 1081 ticks")
add_test(NAME cli_present_saved_scene_opens COMMAND ${cli} scene check ${present_dir}/presented.gltf)
set_tests_properties(cli_present_saved_scene_opens PROPERTIES FIXTURES_REQUIRED presentation PASS_REGULAR_EXPRESSION "16 buildings")
# The shipped design session (issue 20): a building designed on the ground, raised, deformed,
# saved as a 17th building, and the journal verified.
add_test(NAME cli_present_design_script
         COMMAND ${cli} present ${present_dir}/demo_site.gltf --script ${CMAKE_SOURCE_DIR}/assets/scripts/presentation_design.txt
                 --headless --record ${present_dir}/design.ssrec --save ${present_dir}/designed.glb)
set_tests_properties(cli_present_design_script PROPERTIES FIXTURES_SETUP presentation_design FIXTURES_REQUIRED presentation_clean
                     PASS_REGULAR_EXPRESSION "headless, sketch: designed 1 .*bent designed 1")
add_test(NAME cli_present_design_verifies COMMAND ${cli} verify ${present_dir}/design.ssrec)
set_tests_properties(cli_present_design_verifies PROPERTIES FIXTURES_REQUIRED presentation_design PASS_REGULAR_EXPRESSION "verified [0-9]+ ticks")
add_test(NAME cli_present_designed_scene_opens COMMAND ${cli} scene check ${present_dir}/designed.glb)
set_tests_properties(cli_present_designed_scene_opens PROPERTIES FIXTURES_REQUIRED presentation_design PASS_REGULAR_EXPRESSION "17 buildings")
if(EXISTS ${CMAKE_SOURCE_DIR}/../shared/data/hid/devices)
  add_test(NAME cli_record_hid_hs610 COMMAND ${cli} record --hid ${CMAKE_SOURCE_DIR}/../shared/data/hid/devices/uclogic_v2_Huion_HS610_if0.hid
           --out ${cli_dir}/hs610.ssrec)
  set_tests_properties(cli_record_hid_hs610 PROPERTIES FIXTURES_SETUP hs610_journal
                       PASS_REGULAR_EXPRESSION "recorded [0-9]+ ticks \\([0-9]+ events from 9155 pen reports of 9155\\)")
  add_test(NAME cli_verify_hid_hs610 COMMAND ${cli} verify ${cli_dir}/hs610.ssrec)
  set_tests_properties(cli_verify_hid_hs610 PROPERTIES FIXTURES_REQUIRED hs610_journal PASS_REGULAR_EXPRESSION "verified [0-9]+ ticks")
endif()
