# The long-session check (issue 9): run `sketchstage_soak --minutes 60 --session present|draw`.
add_executable(sketchstage_soak soak_main.cpp soak_scripts.cpp)
target_link_libraries(sketchstage_soak PRIVATE sketchstage_session sketchstage_source_tree)
