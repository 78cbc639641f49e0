// The figures of a periodic force record (vortex shedding behind a body, DFG 2D-2 of Schäfer &
// Turek 1996): over a window of the record, the largest drag and lift (each maximum refined by
// the parabola through its sample and its two neighbours), the lift's period from its upward
// crossings of its mean (linear interpolation between samples), the Strouhal number
// St = L / (U T) and whether the oscillation has settled: the lift's amplitudes of the window's
// first and last full periods agree within a tolerance. A lift whose swing is within 1e-8 of the
// forces' size is no oscillation (zero periods).
#pragma once

#include <vector>

namespace meshfree {

struct SheddingFigures {
  double drag_max = 0.0, lift_max = 0.0, lift_min = 0.0, drag_mean = 0.0;
  int periods = 0;      // full lift periods in the window
  double period = 0.0;  // the lift's mean period (0: fewer than two periods)
  double strouhal = 0.0;
  double amplitude_drift = 0.0;  // |A_last - A_first| / A_last of the lift's peak-to-peak
  bool settled = false;          // periods >= 3 and amplitude_drift <= tol
};

// t increasing; drag and lift the same length as t (coefficients or forces); the window
// t >= from; speed and length: St's reference speed and length.
SheddingFigures shedding_figures(const std::vector<double>& t, const std::vector<double>& drag,
                                 const std::vector<double>& lift, double from, double speed,
                                 double length, double settle_tol = 0.01);

}  // namespace meshfree
