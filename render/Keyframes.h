#pragma once
// Values given at key frames and interpolated between them, for animated scene values
// (render/SceneDocument.h). A value is a list of numbers (one for a number, three for a vector,
// more for a list of rows). Smooth interpolation is the C1 cubic Hermite spline through the keys
// with Catmull-Rom tangents - each key's tangent the slope between its neighbours, one-sided at
// the ends - which for unevenly spaced keys uses the frames' spacing, so linear data stay linear.
// Before the first key the value is the first key's, after the last the last's - except on a
// cyclic track, whose keys repeat every `period` frames: after the last key the value goes on to
// the first, which it reaches at the first key's frame plus the period, and each key's tangent
// takes its neighbours across the seam, so a loop closes without a kink.
//
//   Track eye({0, 30, 60}, {{0, 0, 100}, {100, 0, 0}, {0, 0, -100}}, Interpolation::Smooth);
//   Track turn({0, 20, 40}, {{0}, {1}, {4}}, Interpolation::Smooth, 60.0);   // cyclic, period 60
//   std::vector<double> p = eye.at(12.0), v = eye.derivative(12.0);  // per frame

#include <vector>

namespace volt {

class Track {
public:
    enum class Interpolation { Linear, Smooth };
    /// `frames` strictly increasing, one value (all of the same length) for each; a period > 0,
    /// longer than the keys' span, makes the track cyclic.
    Track(std::vector<double> frames, std::vector<std::vector<double>> values, Interpolation interpolation,
          double period = 0.0);

    std::vector<double> at(double frame) const;
    /// The rate of change per frame (0 outside the keys).
    std::vector<double> derivative(double frame) const;

private:
    /// The key interval holding `frame` and the position s in [0, 1] within it.
    std::size_t interval(double frame, double& s) const;
    /// Key i's tangent (per frame) for component c.
    double tangent(std::size_t i, std::size_t c) const;

    /// A cyclic track's frame brought into [first key, first key + period).
    double wrapped(double frame) const;

    std::vector<double> frames_;
    std::vector<std::vector<double>> values_;
    Interpolation interpolation_;
    double period_ = 0.0;
};

}  // namespace volt
