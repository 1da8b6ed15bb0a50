sketchstage_test(layout_tests
  SOURCES
    bend_lean_test.cpp
    layout_forces_test.cpp
    layout_integrator_test.cpp
    automatic_layout_system_test.cpp
  LIBS sketchstage_systems
  PROPERTIES LABELS layout)

# The demo site needs the scene loader and the presentation session.
sketchstage_test(layout_demo_site_tests
  SOURCES automatic_layout_demo_site_test.cpp
  LIBS sketchstage_session
  PROPERTIES LABELS layout)
