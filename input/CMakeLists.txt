# input: tablet devices and recorded event streams -> PenSample. Knows nothing of geometry.
add_library(hexpen_input
  pen_sample.cpp
  evemu_reader.cpp
  evtest_reader.cpp
  libinput_record_reader.cpp
  evdev_pen_decoder.cpp
  hid_recording.cpp
  hid_descriptor.cpp
  hid_pen_decoder.cpp
  wacom_models.cpp
  wacom_intuos_decoder.cpp
  wacom_graphire_decoder.cpp
  wacom_bpt_decoder.cpp
  wacom_dtu_decoder.cpp
  pen_report_decoder.cpp
  stroke.cpp
  stroke_smoothing.cpp
  tablet_mapping.cpp
  replay_summary.cpp
  tablet_detection.cpp
  libwacom_info.cpp
  evemu_writer.cpp
  evdev_device.cpp
  device_enumeration.cpp
)
target_include_directories(hexpen_input PUBLIC ${PROJECT_SOURCE_DIR})
target_compile_options(hexpen_input PRIVATE ${HEXPEN_WARNINGS})
target_link_libraries(hexpen_input PRIVATE PkgConfig::LIBEVDEV PkgConfig::LIBUDEV PkgConfig::HIDAPI PkgConfig::LIBWACOM)
