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
  scene_render_bench.cpp
  layout_bench.cpp
  hid_bench.cpp
)
target_link_libraries(sketchstage_bench PRIVATE sketchstage_game benchmark::benchmark benchmark::benchmark_main)

# Frame times as a presenter sees them, on whichever GL: tools/bench/gpu_frames.sh runs it on a GPU.
add_executable(sketchstage_frame_times frame_times.cpp)
target_link_libraries(sketchstage_frame_times PRIVATE sketchstage_game)
