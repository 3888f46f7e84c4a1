#pragma once
// Writes evemu-record text, incrementally: the header once, then each event, flushed at every
// SYN_REPORT so that a crash loses at most the frame in progress.
#include <cstdio>
#include <string>

#include "input/evdev_recording.hpp"

namespace hexpen::input {

class EvemuWriter {
 public:
  // Throws RecordingError naming the path when it cannot be created.
  EvemuWriter(const std::string& path, const EvdevDevice& device);
  ~EvemuWriter();
  EvemuWriter(const EvemuWriter&) = delete;
  EvemuWriter& operator=(const EvemuWriter&) = delete;

  void write(const EvdevEvent& event);
  std::uint64_t frames() const { return frames_; }

 private:
  std::FILE* file_ = nullptr;
  std::string path_;
  std::uint64_t frames_ = 0;
};

}  // namespace hexpen::input
