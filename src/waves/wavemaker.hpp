// Wavemaker theory (Biesel 1951; Dean & Dalrymple 1991, sec. 6.3). No SPH in here.
#pragma once
#include <vector>

#include "waves/dispersion.hpp"

namespace waves {

// Piston wavemaker: far-field height over full stroke,
//   H/S = 2 (cosh 2kh - 1) / (sinh 2kh + 2kh).
double piston_height_over_stroke(double kh);

// Flap hinged at the bed: H/S = 4 (sinh kh / kh) (kh sinh kh - cosh kh + 1) / (sinh 2kh + 2kh),
// S the stroke at the still-water level.
double flap_height_over_stroke(double kh);

// The piston's evanescent near field (Havelock 1929): the paddle velocity expanded in the
// depth modes gives, for each evanescent mode n, a surface amplitude at the paddle
//   |eta_n| / S = 2 sin^2(kappa_n h) / (2 kappa_n h + sin 2 kappa_n h)
// decaying as exp(-kappa_n x) and in quadrature with the progressive wave.
struct EvanescentMode { double kappa, amplitude_over_stroke; };
std::vector<EvanescentMode> piston_evanescent_modes(double depth_m, double period_s, int count, double g = standard_gravity);
// Distance from the paddle beyond which the evanescent modes' summed surface amplitude is
// below `fraction` of the progressive wave's amplitude H/2.
double piston_near_field_extent(double depth_m, double period_s, double fraction = 0.01, double g = standard_gravity);

// Stokes second-order free surface (Dean & Dalrymple 1991, eq. 11.36):
//   eta = a cos(theta) + (k a^2 / 4) cosh(kh) (2 + cosh 2kh) / sinh^3(kh) cos(2 theta).
// Valid while the Ursell number H L^2 / h^3 stays below about 26 (beyond: cnoidal waves) and the
// second harmonic stays below a quarter of the first.
double stokes2_elevation(double amplitude_m, double k, double depth_m, double theta);
double stokes2_second_harmonic(double amplitude_m, double k, double depth_m);
double ursell_number(double height_m, double wavelength_m, double depth_m);

// Second-order piston wavemaker theory for a regular wave (Schaffer 1996, its superharmonic part
// for one frequency; Madsen 1971 beside it). A piston moving X(t) = (S/2) sin(omega t) makes,
// beside the first-order wave of height H = S x (H/S), the second harmonic bound to it (Stokes's
// a2_bound, travelling with the first harmonic at wavenumber 2k) and a spurious free second
// harmonic of wavenumber k2 (omega2^2 = g k2 tanh k2 h at omega2 = 2 omega) travelling at its own,
// slower speed. Adding X2 sin(2 omega t) to the motion cancels the free harmonic.
// The free harmonic is found as Schaffer found it: the first-order solution with its evanescent
// modes a_n cosh(k_n (z + h)) e^(-i k_n x) (k_n = -i kappa_n), the second-order free-surface
// forcing of every pair (m, n) of them answered by its bound wave at k_m + k_n, and the paddle's
// second-order condition phi2_x = dX2/dt - X1 phi1_xx projected on the free propagating mode at
// 2 omega (the pair and paddle sums truncated at `modes` evanescent modes; converged to 1e-4 by
// 200). Madsen's (1971) closed form, X2 = H^2 / (32 h) (3 cosh kh / sinh^3 kh - 2 / m1) with
// m1 = H/S, leaves out the near field and is reported beside it: at kh = 0.6 its free harmonic
// is 10 % too small (the reference tank agrees with the complete value within 0.3 %).
// Valid while the second harmonic is a small correction (Ursell number below about 26).
struct PistonSecondOrder {
  double kh, k2h;                 // first-order and free second-harmonic wavenumbers times depth
  double second_order_amplitude_m;  // X2, the paddle's second harmonic in phase with sin(2 omega t)
  double second_order_quadrature_m; // and its part in phase with cos(2 omega t) (the near field's; small)
  double bound_second_harmonic_m;   // a2 bound (Stokes), in phase with cos(2 (k x - omega t))
  double free_second_harmonic_m;    // the free harmonic's amplitude a first-order paddle makes:
                                    // m1(k2 h) |X2| (the wave the paddle's X2 would make, opposed)
  double madsen_second_order_amplitude_m;  // Madsen's X2
  double madsen_free_second_harmonic_m;    // m1(k2 h) x Madsen's X2
  int modes;                        // evanescent modes kept
};
PistonSecondOrder piston_second_order(double depth_m, double period_s, double height_m, double g = standard_gravity,
                                      int modes = 200);

// A periodic broadband piston signal for measuring a transfer function over a band in one run
// (a "multisine"): the sum of sines at the odd multiples n / T_r of the repeat frequency 1/T_r in
// [f_min, f_max], each with the stroke that Biesel's transfer function gives for the same target
// height H, and Schroeder's (1970) low-peak phases phi_j = -pi j (j - 1) / N. Odd multiples only:
// every second-order sum or difference frequency then falls on an even multiple, between the
// components, so quadratic interactions do not bias the components' amplitudes. The signal
// repeats exactly every T_r: over a whole number of repeats the components are orthogonal.
// The orders n (odd, n / repeat_s in [f_min, f_max]) of a multisine's components; empty if none.
std::vector<int> multisine_orders(double repeat_s, double f_min_hz, double f_max_hz);
struct MultisineComponent {
  double frequency_hz, stroke_m, phase_rad, height_m;
};
std::vector<MultisineComponent> piston_multisine(double depth_m, double repeat_s, double f_min_hz,
                                                 double f_max_hz, double height_m, double g = standard_gravity);

}  // namespace waves
