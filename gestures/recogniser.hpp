#pragma once
// A template recogniser for pen gestures, invariant to position, size and drawing direction,
// and to rotation as far as each class allows (Protractor's closed-form best rotation, clamped
// to the class's tolerance, so that `v` and `caret` stay apart). Multistroke gestures are
// matched as their strokes joined in drawing order. The best few templates are ranked again by
// dynamic time warping, which lines up corners drawn at different places along the stroke
// (a check's short arm, a brace's nub). A stroke that matches nothing well enough
// is no gesture: recognise() says so, with the best score, so geometry is not taken for commands.
#include <string>
#include <vector>

#include "gestures/stroke2d.hpp"

namespace hexpen::gestures {

struct Recognition {
  std::string name;     // empty: no gesture (rejected)
  double score = 0;     // cosine similarity after the best allowed rotation, -1..1
  std::string best;     // the best template's name even when rejected: the best score less a
                        // small penalty for a total turning unlike the drawing's
};

class Recogniser {
 public:
  explicit Recogniser(double accept_score = 0.90) : accept_score_(accept_score) {}

  // `rotation_tolerance_deg`: how far the drawing may be turned from the template (180: any).
  void add(const std::string& name, const MultiStroke& example, double rotation_tolerance_deg = 30);
  Recognition recognise(const MultiStroke& strokes) const;
  std::size_t size() const { return templates_.size(); }

 private:
  struct Template {
    std::string name;
    std::vector<double> vector;  // gesture_vector()
    double turning;              // its total absolute turning, radians
    double cos_tolerance, sin_tolerance;
  };
  struct Match {
    double score;     // similarity after the best allowed rotation
    double cos, sin;  // that rotation
  };
  static Match similarity(const Template& t, const std::vector<double>& drawing);
  static double warped_distance(const Template& t, const std::vector<double>& drawing, const Match& m);
  double accept_score_;
  std::vector<Template> templates_;
};

// The recogniser's vector of a gesture: its strokes joined, half stretched towards a square box
// when not flat (recogniser.cpp, kFlatAspect), resampled to 32 points, centred
// and scaled to unit length (64 numbers), then the 31 unit tangents between them (62 numbers).
std::vector<double> gesture_vector(const MultiStroke& strokes);

}  // namespace hexpen::gestures
