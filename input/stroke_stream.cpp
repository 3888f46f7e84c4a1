#include "input/stroke_stream.hpp"

#include <stdexcept>

namespace hexpen::input {

StrokeStreamEnd read_strokes(PenSource& source, const std::function<void(Stroke&&)>& on_stroke, int timeout_ms,
                             int max_timeouts) {
  StrokeStreamEnd end;
  StrokeBuilder builder;
  std::vector<PenSample> batch;
  int idle = 0;
  auto deliver = [&](std::optional<Stroke> s) {
    if (!s) return;
    ++end.strokes;
    if (on_stroke) on_stroke(std::move(*s));
  };
  for (;;) {
    batch.clear();
    PenSource::Status status;
    try {
      status = source.read(batch, timeout_ms);
    } catch (const std::exception& e) {
      end.error = source.describe() + ": " + e.what();
      status = PenSource::Status::Ended;
    }
    for (const auto& s : batch) deliver(builder.feed(s));
    end.samples += batch.size();
    if (status == PenSource::Status::Ended) break;
    idle = status == PenSource::Status::Timeout ? idle + 1 : 0;
    if (max_timeouts >= 0 && idle > max_timeouts) break;
  }
  end.cut_mid_stroke = builder.in_stroke();
  deliver(builder.finish());
  return end;
}

}  // namespace hexpen::input
