// engine::Step allocates nothing (STYLE.md: no allocation after set-up). This program replaces
// the global allocation functions with counting versions: operator new and delete, and the C
// allocator underneath them, through which Eigen allocates. A counter armed around the steps of
// whole runs, on the reference model and on variants that exercise every optional path, must
// stay at zero.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>

#include "engine/model.h"
#include "engine/scenario.h"
#include "engine/state.h"
#include "engine/step.h"

extern "C" {
void* __libc_malloc(size_t size);
void* __libc_calloc(size_t count, size_t size);
void* __libc_realloc(void* p, size_t size);
void* __libc_memalign(size_t alignment, size_t size);
void __libc_free(void* p);
}

namespace {

std::atomic<bool> armed{false};
std::atomic<long> allocations{0};

void Count() {
  if (armed.load(std::memory_order_relaxed)) allocations.fetch_add(1, std::memory_order_relaxed);
}

}  // namespace

extern "C" {
void* malloc(size_t size) {
  Count();
  return __libc_malloc(size);
}
void* calloc(size_t count, size_t size) {
  Count();
  return __libc_calloc(count, size);
}
void* realloc(void* p, size_t size) {
  Count();
  return __libc_realloc(p, size);
}
void* aligned_alloc(size_t alignment, size_t size) {
  Count();
  return __libc_memalign(alignment, size);
}
void* memalign(size_t alignment, size_t size) {
  Count();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, size_t alignment, size_t size) {
  Count();
  *out = __libc_memalign(alignment, size);
  return *out ? 0 : ENOMEM;
}
void free(void* p) { __libc_free(p); }
}

void* operator new(size_t size) {
  Count();
  if (void* p = __libc_malloc(size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t size) { return operator new(size); }
void* operator new(size_t size, std::align_val_t alignment) {
  Count();
  if (void* p = __libc_memalign(static_cast<size_t>(alignment), size ? size : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](size_t size, std::align_val_t alignment) {
  return operator new(size, alignment);
}
void operator delete(void* p) noexcept { __libc_free(p); }
void operator delete[](void* p) noexcept { __libc_free(p); }
void operator delete(void* p, size_t) noexcept { __libc_free(p); }
void operator delete[](void* p, size_t) noexcept { __libc_free(p); }
void operator delete(void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, std::align_val_t) noexcept { __libc_free(p); }
void operator delete(void* p, size_t, std::align_val_t) noexcept { __libc_free(p); }
void operator delete[](void* p, size_t, std::align_val_t) noexcept { __libc_free(p); }

namespace mrcov::engine {
namespace {

// Allocations made by the K steps of one run (set-up excluded).
long StepAllocations(const Scenario& scenario, Algorithm algorithm, bool with_profile) {
  const Model model = Compile(scenario, algorithm);
  State state = MakeState(model, 12345);
  Scratch scratch = MakeScratch(model);
  PartitionAndGoals(model, state, scratch);
  StageProfile profile;
  allocations = 0;
  armed = true;
  for (int k = 0; k < model.iterations; ++k) {
    Step(model, state, scratch, with_profile ? &profile : nullptr);
  }
  armed = false;
  return allocations.load();
}

TEST(StepAllocation, CountingAllocatorSeesAllocations) {
  allocations = 0;
  armed = true;
  Eigen::ArrayXd* array = new Eigen::ArrayXd(100);  // operator new, then Eigen's malloc
  armed = false;
  EXPECT_EQ(allocations.load(), 2);
  delete array;
}

struct Variant {
  std::string name;
  Scenario scenario;
};

std::vector<Variant> Variants() {
  std::vector<Variant> variants;
  variants.push_back({"reference", Scenario{}});
  Scenario uniform;
  uniform.samples.kind = SampleKind::kUniform;
  uniform.samples.uniform_count = 3000;
  variants.push_back({"uniform samples", uniform});
  Scenario drifting;
  drifting.density[0].mean_velocity = {0.01, -0.005};
  variants.push_back({"drifting density", drifting});
  Scenario noisy;
  noisy.sensing.position_noise = 0.05;
  noisy.sensing.velocity_estimator = VelocityEstimator::kLeastSquares;
  noisy.obstacles[0].aggressiveness = 9.0;
  variants.push_back({"noisy sensing, least squares", noisy});
  Scenario crowded;
  crowded.obstacles.push_back(ObstacleDef{.start = {9.0, 6.0}, .velocity = {-0.04, 0.01}});
  crowded.robots.starts.clear();
  for (int i = 0; i < 50; ++i) {
    crowded.robots.starts.push_back({0.1 + 0.19 * (i % 10), 0.1 + 0.19 * (i / 10)});
  }
  crowded.iterations = 100;
  variants.push_back({"two obstacles, 50 robots", crowded});
  return variants;
}

TEST(StepAllocation, StepAllocatesNothing) {
  for (const Variant& variant : Variants()) {
    for (Algorithm algorithm : {Algorithm::kExisting, Algorithm::kModified}) {
      for (bool with_profile : {false, true}) {
        EXPECT_EQ(StepAllocations(variant.scenario, algorithm, with_profile), 0)
            << variant.name << ", " << AlgorithmName(algorithm)
            << (with_profile ? ", with profile" : "");
      }
    }
  }
}

}  // namespace
}  // namespace mrcov::engine
