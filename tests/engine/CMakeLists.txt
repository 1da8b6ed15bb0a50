sketchstage_test(engine_tests
  SOURCES
    ecs/world_test.cpp
    ecs/view_test.cpp
    ecs/snapshot_test.cpp
    ecs/group_test.cpp
    core/state_hasher_test.cpp
    core/prng_test.cpp
    core/atomic_file_test.cpp
    core/portable_math_test.cpp
    core/civil_time_test.cpp
    core/vertex_normals_test.cpp
    core/view_volume_test.cpp
    time/fixed_timestep_test.cpp
    input/quantize_test.cpp
    input/keys_test.cpp
    input/input_gate_test.cpp
    input/script_test.cpp
    input/script_writer_test.cpp
    journal/journal_round_trip_test.cpp
    journal/journal_damage_test.cpp
    journal/journal_versions_test.cpp
  LIBS sketchstage_engine)

add_subdirectory(hid)
add_subdirectory(platform)
add_subdirectory(gltf)
