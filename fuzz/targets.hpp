#pragma once
// hexpen's fuzz targets: one per parser of input it does not control. Each takes arbitrary
// bytes, runs the parser and everything downstream of it, and must never crash, leak or hit
// undefined behaviour; errors the parser reports (the exceptions it documents) are fine.
// fuzz/libfuzzer_entry.cpp turns each into a libFuzzer harness (scripts/fuzz), and
// tests/fuzz/corpus_test.cpp runs each over its seed corpus and crash regressions.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace hexpen::fuzz {

using Target = int (*)(const std::uint8_t* data, std::size_t size);

int evemu(const std::uint8_t* data, std::size_t size);             // evemu-record text
int libinput_record(const std::uint8_t* data, std::size_t size);   // libinput record YAML
int evtest(const std::uint8_t* data, std::size_t size);            // evtest text
int hid_recorder(const std::uint8_t* data, std::size_t size);      // hid-recorder text
int hid_descriptor(const std::uint8_t* data, std::size_t size);    // descriptor bytes, then reports
int wacom_reports(const std::uint8_t* data, std::size_t size);     // product ID, then reports
int journal(const std::uint8_t* data, std::size_t size);           // journal command lines
int gesture_templates(const std::uint8_t* data, std::size_t size); // templates and bindings
int stroke_dataset(const std::uint8_t* data, std::size_t size);    // labelled strokes, beautified
int expected_primitives(const std::uint8_t* data, std::size_t size);  // class -> primitive table

struct NamedTarget {
  std::string_view name;
  Target run;
};

inline constexpr NamedTarget kTargets[] = {
    {"evemu", evemu},
    {"libinput_record", libinput_record},
    {"evtest", evtest},
    {"hid_recorder", hid_recorder},
    {"hid_descriptor", hid_descriptor},
    {"wacom_reports", wacom_reports},
    {"journal", journal},
    {"gesture_templates", gesture_templates},
    {"stroke_dataset", stroke_dataset},
    {"expected_primitives", expected_primitives},
};

}  // namespace hexpen::fuzz
