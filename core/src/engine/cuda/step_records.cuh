#pragma once
// The few bytes a step leaves on the device for the host: the reductions Δt comes from, the step
// chosen from them on the device, and what the guard found in the new state.
// They sit in one allocation, so that one copy brings a whole step's back.
#include <cstring>

#include "device_array.cuh"
#include "integrator_kernels.cuh"

namespace sph::cuda {

inline float float_of_bits(unsigned int bits) {
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

struct StepRecords {
  StepReduction red;
  StepChoice choice;
  GuardRecord guard;
};

class StepRecordStore {
 public:
  void init() { d_.resize(1); }
  StepReduction* reduction() { return &d_.data()->red; }
  StepChoice* choice() { return &d_.data()->choice; }
  GuardRecord* guard() { return &d_.data()->guard; }

  // All-zero bits: 0.f maxima, no failure, no guard code.
  void reset() { check(cudaMemsetAsync(d_.data(), 0, sizeof(StepRecords)), "step records reset"); }
  void reset_guard() { check(cudaMemsetAsync(guard(), 0, sizeof(GuardRecord)), "guard reset"); }

  // Each waits for the work queued before it.
  StepRecords read() {
    StepRecords h{};
    check(cudaMemcpy(&h, d_.data(), sizeof h, cudaMemcpyDeviceToHost), "step records");
    return h;
  }
  GuardRecord read_guard() {
    GuardRecord g{};
    check(cudaMemcpy(&g, guard(), sizeof g, cudaMemcpyDeviceToHost), "guard");
    return g;
  }

 private:
  DeviceArray<StepRecords> d_;
};

}  // namespace sph::cuda
