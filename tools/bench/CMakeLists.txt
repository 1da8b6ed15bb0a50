# Benchmarks (Google Benchmark). Run: build/gcc-release/tools/bench/sketchstage_bench
find_package(benchmark REQUIRED)
add_executable(sketchstage_bench
  ecs_bench.cpp
  hash_bench.cpp
  journal_bench.cpp
  replay_bench.cpp
  contour_bench.cpp
  posturing_bench.cpp
  recognition_bench.cpp
  presentation_bench.cpp
  presentation_frame_bench.cpp
  scene_load_bench.cpp
  scene_render_bench.cpp
  layout_bench.cpp
  hid_bench.cpp
  startup_bench.cpp
)
target_link_libraries(sketchstage_bench PRIVATE sketchstage_game sketchstage_source_tree benchmark::benchmark benchmark::benchmark_main)
target_compile_definitions(sketchstage_bench PRIVATE SKETCHSTAGE_PROGRAM_PATH="$<TARGET_FILE:sketchstage>")
add_dependencies(sketchstage_bench sketchstage)

# Frame times as a presenter sees them, on whichever GL: tools/bench/gpu_frames.sh runs it on a GPU.
add_executable(sketchstage_frame_times frame_times.cpp)
target_link_libraries(sketchstage_frame_times PRIVATE sketchstage_game sketchstage_source_tree)

# It runs (tools/bench/gpu_frames.sh uses it on a GPU): a few small frames. Here, as the bench is
# built only where SKETCHSTAGE_BUILD_BENCH is on.
add_test(NAME frame_times_runs COMMAND sketchstage_frame_times --gl osmesa --size 64x36 --msaa 1 --shadow-map 256 --frames 10)
set_tests_properties(frame_times_runs PROPERTIES PASS_REGULAR_EXPRESSION "10 frames at 64x36, outlined, MSAA 1x, shadow map 256, by OSMesa: .* frames per second, p50 [0-9.]+ ms, p99 [0-9.]+ ms")
