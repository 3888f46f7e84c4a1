set_property(DIRECTORY APPEND PROPERTY LABELS udev)
hexpen_test(test_udev
  SOURCES udev_rules_test.cpp
  LIBS ""
  LABEL sanitize)
