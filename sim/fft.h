// diffloc: real-to-complex FFTs of any length, for impulse responses, convolution and SRP-PHAT.
//
// Backed by FFTW3 (Debian's libfftw3-dev): its plans are the fastest here at both the 512-point
// frames of SRP-PHAT and the 2^15–2^21-point convolutions of whole recordings. FFTW is GPL-2+;
// a permissive build can swap in KissFFT behind this one interface without touching callers.
#pragma once

#include <complex>
#include <memory>
#include <vector>

namespace diffloc {

// One transform length n (even, ≥ 2; std::invalid_argument otherwise). Forward: n real samples →
// n/2 + 1 bins, X_k = Σ_t x_t e^{−2πikt/n}. Inverse: n/2 + 1 bins → n real samples, scaled by 1/n
// so Inverse(Forward(x)) = x. Not thread-safe (plans share FFTW's planner); one object per thread.
class RealFft {
 public:
  explicit RealFft(int n);
  ~RealFft();
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;

  int size() const { return n_; }
  int bins() const { return n_ / 2 + 1; }

  // `in` holds at most n samples (zero-padded to n); `out` is resized to bins().
  void Forward(const double* in, int count, std::vector<std::complex<double>>* out);
  void Forward(const std::vector<double>& in, std::vector<std::complex<double>>* out) {
    Forward(in.data(), static_cast<int>(in.size()), out);
  }
  // `in` must hold bins() values; `out` is resized to n.
  void Inverse(const std::vector<std::complex<double>>& in, std::vector<double>* out);
  // A band-limited inverse for a caller that keeps a scaled float copy of a few samples: the
  // bins kmin..kmax are band[0 .. kmax − kmin] (0 ≤ kmin ≤ kmax < bins()), every other bin is 0;
  // then out[i] = float(x_i · scale) for the samples x of Inverse (the same doubles), for i < head
  // and i ≥ n − tail only (head + tail ≤ n); the rest of `out`'s n floats is not written.
  void InverseBand(const std::complex<double>* band, int kmin, int kmax, double scale, int head,
                   int tail, float* out);

  // The smallest power of two ≥ n.
  static int NextPowerOfTwo(int n);

 private:
  struct Plans;
  void ExecuteInverse(const std::vector<std::complex<double>>& in);
  int n_;
  std::unique_ptr<Plans> plans_;
};

// out[k] = in[k] · e^{−jθk} for k < out->size() (`in` at least as long): a delay of θ n / 2π
// samples on a transform of length n. The phases e^{−jθi} for i < 32 come by recurrence, then each
// block of 32 bins from cos and sin of θ·(its first k): the products within a block are
// independent (the loop vectorises), and the rounding grows over 32 steps rather than over the
// bins. The products are written out in reals: the values std::complex's operator* gives for
// finite factors, without its per-product check for infinities.
void ApplyLinearPhase(const std::complex<double>* in, double theta,
                      std::vector<std::complex<double>>* out);

}  // namespace diffloc
