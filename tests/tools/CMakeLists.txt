sketchstage_test(demo_site_tests
  SOURCES demo_site/demo_site_test.cpp
  LIBS sketchstage_demo_site)
