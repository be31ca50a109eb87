#include "sim/fft.h"

#include <fftw3.h>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <stdexcept>

namespace diffloc {
namespace {
// FFTW's planner is not thread-safe (only fftw_execute is): plans are made and destroyed under
// one lock, so that runs on several threads (bench, sweep) may each own transforms.
std::mutex& PlannerMutex() {
  static std::mutex m;
  return m;
}
}  // namespace

struct RealFft::Plans {
  double* time = nullptr;
  fftw_complex* freq = nullptr;
  fftw_plan forward = nullptr;
  fftw_plan inverse = nullptr;
};

RealFft::RealFft(int n) : n_(n), plans_(std::make_unique<Plans>()) {
  if (n < 2 || n % 2 != 0) throw std::invalid_argument("RealFft: length must be even and >= 2");
  plans_->time = fftw_alloc_real(n);
  plans_->freq = fftw_alloc_complex(n / 2 + 1);
  // FFTW_ESTIMATE: no timing runs, so plans (and results) do not depend on the machine's load.
  const std::lock_guard<std::mutex> lock(PlannerMutex());
  plans_->forward = fftw_plan_dft_r2c_1d(n, plans_->time, plans_->freq, FFTW_ESTIMATE);
  plans_->inverse = fftw_plan_dft_c2r_1d(n, plans_->freq, plans_->time, FFTW_ESTIMATE);
  if (!plans_->time || !plans_->freq || !plans_->forward || !plans_->inverse)
    throw std::runtime_error("RealFft: FFTW could not plan a transform");
}

RealFft::~RealFft() {
  const std::lock_guard<std::mutex> lock(PlannerMutex());
  fftw_destroy_plan(plans_->forward);
  fftw_destroy_plan(plans_->inverse);
  fftw_free(plans_->time);
  fftw_free(plans_->freq);
}

void RealFft::Forward(const double* in, int count, std::vector<std::complex<double>>* out) {
  const int m = std::min(count, n_);
  std::copy(in, in + m, plans_->time);
  std::fill(plans_->time + m, plans_->time + n_, 0.0);
  fftw_execute(plans_->forward);
  out->resize(bins());
  for (int k = 0; k < bins(); ++k) (*out)[k] = {plans_->freq[k][0], plans_->freq[k][1]};
}

void RealFft::ExecuteInverse(const std::vector<std::complex<double>>& in) {
  if (static_cast<int>(in.size()) != bins())
    throw std::invalid_argument("RealFft::Inverse: wrong number of bins");
  for (int k = 0; k < bins(); ++k) {
    plans_->freq[k][0] = in[k].real();
    plans_->freq[k][1] = in[k].imag();
  }
  fftw_execute(plans_->inverse);  // c2r destroys its input; it is our scratch copy
}

void RealFft::Inverse(const std::vector<std::complex<double>>& in, std::vector<double>* out) {
  ExecuteInverse(in);
  out->resize(n_);
  const double scale = 1.0 / n_;
  for (int i = 0; i < n_; ++i) (*out)[i] = plans_->time[i] * scale;
}

void RealFft::InverseBand(const std::complex<double>* band, int kmin, int kmax, double scale,
                          int head, int tail, float* out) {
  if (kmin < 0 || kmax < kmin || kmax >= bins() || head < 0 || tail < 0 || head + tail > n_)
    throw std::invalid_argument("RealFft::InverseBand: band or samples out of range");
  // c2r destroys its input: every bin is written each time. fftw_complex is double[2], laid out
  // as std::complex<double> is.
  double* freq = plans_->freq[0];
  std::fill(freq, freq + 2 * kmin, 0.0);
  std::copy(reinterpret_cast<const double*>(band),
            reinterpret_cast<const double*>(band + (kmax - kmin + 1)), freq + 2 * kmin);
  std::fill(freq + 2 * (kmax + 1), freq + 2 * bins(), 0.0);
  fftw_execute(plans_->inverse);
  const double unit = 1.0 / n_;
  const double* x = plans_->time;
  for (int i = 0; i < head; ++i) out[i] = static_cast<float>(x[i] * unit * scale);
  for (int i = n_ - tail; i < n_; ++i) out[i] = static_cast<float>(x[i] * unit * scale);
}

void ApplyLinearPhase(const std::complex<double>* in, double theta,
                      std::vector<std::complex<double>>* out) {
  constexpr int kBlock = 32;
  const int count = static_cast<int>(out->size());
  double base_re[kBlock], base_im[kBlock];
  base_re[0] = 1.0;
  base_im[0] = 0.0;
  const double step_re = std::cos(theta), step_im = -std::sin(theta);
  for (int i = 1; i < kBlock; ++i) {
    base_re[i] = base_re[i - 1] * step_re - base_im[i - 1] * step_im;
    base_im[i] = base_re[i - 1] * step_im + base_im[i - 1] * step_re;
  }
  std::complex<double>* o = out->data();
  for (int first = 0; first < count; first += kBlock) {
    const double block_re = std::cos(theta * first), block_im = -std::sin(theta * first);
    const int n = std::min(kBlock, count - first);
    const std::complex<double>* x = in + first;
    std::complex<double>* y = o + first;
    for (int i = 0; i < n; ++i) {
      const double r_re = block_re * base_re[i] - block_im * base_im[i];
      const double r_im = block_re * base_im[i] + block_im * base_re[i];
      const double x_re = x[i].real(), x_im = x[i].imag();
      y[i] = {x_re * r_re - x_im * r_im, x_re * r_im + x_im * r_re};
    }
  }
}

int RealFft::NextPowerOfTwo(int n) {
  int p = 1;
  while (p < n) p <<= 1;
  return p;
}

}  // namespace diffloc
