// What a neighbour entry of the fluid pass costs, and what would make it cheaper: a stand-alone
// model of the production preset's fluid pair pass (src/sph/fluid_pair_pass.hpp with continuity,
// the pressure gradient, laminar viscosity and delta-SPH's diffusion; Wendland C2 at h = 2.5 dx,
// Verlet rows of radius 1.1 x 2h padded to 8) on a jittered square lattice of 400 x 25
// particles, timed in four forms on one thread:
//   gather      the solver's form: every entry of the full row, neighbours' fields gathered;
//   contiguous  the same lanes and arithmetic with neighbours j = i - 44 + k, so the fields come
//               by plain vector loads (wrong physics, the cost of the gathers only);
//   half        each pair once: rows hold j > i, the pair's terms go to i in the lane sums and
//               to j by scatter (the symmetric pass, without its thread colouring);
//   float       the gather form with the pair arithmetic in single precision (positions'
//               differences taken in double), 16 lanes a vector.
// Built and run by tools/pair-loop-bench.sh with the solver's compiler flags. Prints ns per
// entry of the full list (lower is faster) for each form, best of `repeats` (default 5).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

constexpr int NX = 400, NY = 25, n = NX * NY;
constexpr double h = 2.5, support = 2 * h, radius = 1.1 * support, inv_h = 1 / h;
constexpr double grad_factor = -5.0, eta2 = 0.01 * h * h, delta_coefficient = 0.3, four_nu = 4e-6;
constexpr int sweeps = 40;

struct Rows {
  std::vector<std::uint32_t> start{0}, size, index;
  void add(std::vector<std::uint32_t> row, std::uint32_t self) {
    const auto m = static_cast<std::uint32_t>(row.size());
    size.push_back(m);
    const std::uint32_t padded = (m + 7) / 8 * 8;
    row.resize(padded, m ? row[m - 1] : self);
    index.insert(index.end(), row.begin(), row.end());
    start.push_back(static_cast<std::uint32_t>(index.size()));
  }
};

template <class Real>
struct Fields {
  std::vector<double> x, y;
  std::vector<Real> vx, vy, rho, p_over_rho2, gx, gy;
};

template <class Real>
Fields<Real> lattice() {
  Fields<Real> f;
  for (auto* v : {&f.x, &f.y}) v->resize(n);
  for (auto* v : {&f.vx, &f.vy, &f.rho, &f.p_over_rho2, &f.gx, &f.gy}) v->resize(n);
  for (int a = 0; a < NX; ++a)
    for (int b = 0; b < NY; ++b) {
      const int i = a * NY + b;
      f.x[i] = a + 0.05 * std::sin(1.7 * i);
      f.y[i] = b + 0.05 * std::cos(2.3 * i);
      f.vx[i] = Real(0.1 * std::sin(0.3 * i));
      f.vy[i] = Real(0.05 * std::cos(0.2 * i));
      f.rho[i] = Real(1000 + std::sin(i));
      f.p_over_rho2[i] = Real(1e-3 * std::cos(i));
      f.gx[i] = Real(0.1 * std::sin(0.7 * i));
      f.gy[i] = Real(-9.8 + 0.1 * std::cos(0.5 * i));
    }
  return f;
}

// The pair's three sums (drho, ax, ay) from i's side, as fluid_pair_pass evaluates them.
template <class Real>
struct PairTerms {
  Real F, vr, diffusion, fx, fy;
};
template <class Real>
inline PairTerms<Real> pair_terms(Real rx, Real ry, bool real, Real vxi, Real vyi, Real rhoi, Real pri, Real gxi,
                                  Real gyi, Real vxj, Real vyj, Real rhoj, Real prj, Real gxj, Real gyj) {
  const Real r2 = rx * rx + ry * ry;
  const bool inside = real & (r2 < Real(support * support)) & (r2 > Real(0));
  const Real t = Real(1) - Real(0.5) * std::sqrt(r2) * Real(inv_h);
  const Real F = inside ? Real(grad_factor) * t * t * t : Real(0);
  const Real vx = vxi - vxj, vy = vyi - vyj, vr = vx * rx + vy * ry;
  const Real a = r2 + Real(eta2), b = rhoj, c = rhoi + rhoj, inv_abc = Real(1) / (a * b * c);
  const Real diffusion = Real(delta_coefficient) * a * c * inv_abc * F *
                         ((rhoi - rhoj) - Real(0.5) * ((gxi + gxj) * rx + (gyi + gyj) * ry));
  const Real coeff = pri + prj, k = Real(four_nu) * F * r2 * a * b * inv_abc;
  return {F, vr, diffusion, -coeff * F * rx + k * vx, -coeff * F * ry + k * vy};
}

enum class Form { gather, contiguous, half };

template <Form form, class Real>
void sweep(const Fields<Real>& f, const Rows& rows, std::vector<double>& ax_out, std::vector<double>& ay_out,
           std::vector<double>& drho_out) {
  if constexpr (form == Form::half) {
    std::fill(ax_out.begin(), ax_out.end(), 0.0);
    std::fill(ay_out.begin(), ay_out.end(), 0.0);
    std::fill(drho_out.begin(), drho_out.end(), 0.0);
  }
  const double *__restrict X = f.x.data(), *__restrict Y = f.y.data();
  const Real *__restrict VX = f.vx.data(), *__restrict VY = f.vy.data(), *__restrict RHO = f.rho.data();
  const Real *__restrict PR = f.p_over_rho2.data(), *__restrict GX = f.gx.data(), *__restrict GY = f.gy.data();
  double *__restrict AX = ax_out.data(), *__restrict AY = ay_out.data(), *__restrict DRHO = drho_out.data();
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(n); ++i) {
    const double xi = X[i], yi = Y[i];
    const Real vxi = VX[i], vyi = VY[i], rhoi = RHO[i], pri = PR[i], gxi = GX[i], gyi = GY[i];
    const std::uint32_t* __restrict nb = rows.index.data() + rows.start[i];
    const std::uint32_t m = rows.size[i], padded = rows.start[i + 1] - rows.start[i];
    const std::uint32_t first = std::min<std::uint32_t>(i > 44 ? i - 44 : 0, n - padded);
    const Real inv_rhoi = Real(1) / rhoi;
    Real ax = 0, ay = 0, drho = 0;
#pragma omp simd reduction(+ : ax, ay, drho)
    for (std::uint32_t k = 0; k < padded; ++k) {
      const std::uint32_t j = form == Form::contiguous ? first + k : nb[k];
      const auto t = pair_terms<Real>(Real(xi - X[j]), Real(yi - Y[j]), k < m, vxi, vyi, rhoi, pri, gxi, gyi, VX[j],
                                      VY[j], RHO[j], PR[j], GX[j], GY[j]);
      drho += t.vr * t.F + t.diffusion;
      ax += t.fx;
      ay += t.fy;
      if constexpr (form == Form::half) {
        if (k < m) {  // j's share: momentum opposite, continuity the same, diffusion opposite with V_i for V_j
          AX[j] -= t.fx;
          AY[j] -= t.fy;
          DRHO[j] += t.vr * t.F - t.diffusion * RHO[j] * inv_rhoi;
        }
      }
    }
    if constexpr (form == Form::half) {
      AX[i] += ax, AY[i] += ay, DRHO[i] += drho;
    } else {
      AX[i] = ax, AY[i] = ay, DRHO[i] = drho;
    }
  }
}

// One timing of `sweeps` sweeps: ns per entry of the full rows.
template <Form form, class Real>
double time_sweeps(const Fields<Real>& f, const Rows& rows, std::size_t full_entries, std::vector<double>& ax,
                   std::vector<double>& ay, std::vector<double>& drho) {
  const auto t0 = std::chrono::steady_clock::now();
  for (int s = 0; s < sweeps; ++s) sweep<form>(f, rows, ax, ay, drho);
  const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return t / sweeps / static_cast<double>(full_entries) * 1e9;
}

// The largest relative difference of two forms' results, particle by particle.
double largest_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double worst = 0, scale = 0;
  for (double v : a) scale = std::max(scale, std::abs(v));
  for (std::size_t i = 0; i < a.size(); ++i) worst = std::max(worst, std::abs(a[i] - b[i]) / scale);
  return worst;
}

}  // namespace

int main(int argc, char** argv) {
  const int repeats = argc > 1 ? std::max(1, std::atoi(argv[1])) : 15;
  const auto f = lattice<double>();
  const auto f32 = lattice<float>();
  Rows full, half;
  for (std::uint32_t i = 0; i < static_cast<std::uint32_t>(n); ++i) {
    std::vector<std::uint32_t> row, upper;
    const int a = static_cast<int>(i) / NY;
    for (int b = std::max(0, a - 7); b <= std::min(NX - 1, a + 7); ++b)
      for (int c = 0; c < NY; ++c) {
        const auto j = static_cast<std::uint32_t>(b * NY + c);
        const double rx = f.x[i] - f.x[j], ry = f.y[i] - f.y[j];
        if (j == i || rx * rx + ry * ry >= radius * radius) continue;
        row.push_back(j);
        if (j > i) upper.push_back(j);
      }
    full.add(row, i);
    half.add(upper, i);
  }
  double real_entries = 0;
  for (auto m : full.size) real_entries += m;
  std::printf("lattice %d x %d, h = 2.5 dx: %.1f neighbours a row (%.1f entries with padding), %.1f in a half row\n", NX, NY,
              real_entries / n, double(full.index.size()) / n, double(half.index.size()) / n);
  const std::size_t entries = full.index.size();
  // The forms interleaved, repeat after repeat, and the best time of each: this virtual
  // machine's speed drifts by tens of per cent within seconds, and the best is the least disturbed.
  constexpr int forms = 4;
  const char* names[forms] = {"gather", "contiguous", "half", "float"};
  const char* notes[forms] = {"the solver's form", "wrong neighbours: what the gathers cost", "each pair once",
                              "single-precision pair arithmetic"};
  std::vector<std::vector<double>> ax(forms, std::vector<double>(n)), ay = ax, drho = ax;
  double best[forms] = {1e300, 1e300, 1e300, 1e300};
  for (int r = 0; r < repeats; ++r) {
    best[0] = std::min(best[0], time_sweeps<Form::gather>(f, full, entries, ax[0], ay[0], drho[0]));
    best[1] = std::min(best[1], time_sweeps<Form::contiguous>(f, full, entries, ax[1], ay[1], drho[1]));
    best[2] = std::min(best[2], time_sweeps<Form::half>(f, half, entries, ax[2], ay[2], drho[2]));
    best[3] = std::min(best[3], time_sweeps<Form::gather>(f32, full, entries, ax[3], ay[3], drho[3]));
  }
  std::printf("ns per entry of the full rows, best of %d interleaved repeats (one thread):\n", repeats);
  for (int k = 0; k < forms; ++k) {
    std::printf("  %-10s  %.2f  %+4.0f %%  %s", names[k], best[k], 100 * (best[k] / best[0] - 1), notes[k]);
    if (k >= 2)
      std::printf(" (results differ from the gather's by %.1e of the largest)",
                  std::max({largest_difference(ax[0], ax[k]), largest_difference(ay[0], ay[k]),
                            largest_difference(drho[0], drho[k])}));
    std::printf("\n");
  }
  return 0;
}
