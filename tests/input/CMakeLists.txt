set_property(DIRECTORY APPEND PROPERTY LABELS input)
hexpen_test(test_input
  SOURCES evemu_reader_test.cpp evdev_pen_decoder_test.cpp hid_descriptor_test.cpp
          hid_pen_decoder_test.cpp hid_recording_test.cpp evtest_reader_test.cpp
          wacom_intuos_decoder_test.cpp wacom_vendor_decoders_test.cpp
          live_device_test.cpp libinput_record_reader_test.cpp
          stroke_test.cpp pen_source_test.cpp stroke_stream_test.cpp
  LIBS hexpen_input
  LABEL sanitize)
hexpen_test(test_input_soak
  SOURCES soak_test.cpp
  LIBS hexpen_input
  LABEL sanitize)
