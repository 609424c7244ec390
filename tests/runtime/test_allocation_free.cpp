// Proof that the loop's cycles do not allocate: this translation unit replaces the global
// operator new/delete with counting versions (they count only on the thread that enables
// counting), runs the HIL loop with the simulated rig, fault injection and the log ring, and
// requires zero allocations during run(). Setup (constructors, the writer thread) happens
// before counting starts, as on the rig.
#include <doctest/doctest.h>

#include <cstdint>
#include <cstdlib>
#include <new>

#include "rig_fixture.hpp"
#include "rtmor/rt/log_writer.hpp"

namespace {
thread_local bool counting = false;
thread_local std::size_t allocations = 0;

void* counted_allocation(std::size_t size) {
  if (counting)
    ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size))
    return p;
  throw std::bad_alloc();
}

// Over-aligned types (alignas above the default new alignment) go through the align_val_t
// forms; without these replacements such an allocation in a cycle would not be counted.
void* counted_aligned_allocation(std::size_t size, std::align_val_t alignment) {
  if (counting)
    ++allocations;
  const auto a = static_cast<std::size_t>(alignment);
  const std::size_t rounded = (size == 0 ? a : (size + a - 1) / a * a);  // aligned_alloc's rule
  if (void* p = std::aligned_alloc(a, rounded))
    return p;
  throw std::bad_alloc();
}
}  // namespace

void* operator new(std::size_t size) {
  return counted_allocation(size);
}
void* operator new[](std::size_t size) {
  return counted_allocation(size);
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocation(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, const std::nothrow_t&) noexcept {
  try {
    return counted_allocation(size);
  } catch (...) {
    return nullptr;
  }
}
void* operator new(std::size_t size, std::align_val_t alignment) {
  return counted_aligned_allocation(size, alignment);
}
void* operator new[](std::size_t size, std::align_val_t alignment) {
  return counted_aligned_allocation(size, alignment);
}
void* operator new(std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  try {
    return counted_aligned_allocation(size, alignment);
  } catch (...) {
    return nullptr;
  }
}
void* operator new[](std::size_t size, std::align_val_t alignment, const std::nothrow_t&) noexcept {
  try {
    return counted_aligned_allocation(size, alignment);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t, std::align_val_t) noexcept {
  std::free(p);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

TEST_CASE("allocation hook: counts an allocation made while counting") {
  counting = true;
  allocations = 0;
  auto* p = new int(3);
  counting = false;
  delete p;
  CHECK(allocations == 1);
}

TEST_CASE("allocation hook: counts an over-aligned allocation too") {
  struct alignas(64) CacheLine {
    unsigned char bytes[64];
  };
  static_assert(alignof(CacheLine) > __STDCPP_DEFAULT_NEW_ALIGNMENT__);
  counting = true;
  allocations = 0;
  auto* one = new CacheLine{};
  auto* many = new CacheLine[3];
  counting = false;
  CHECK(reinterpret_cast<std::uintptr_t>(one) % 64 == 0);
  CHECK(reinterpret_cast<std::uintptr_t>(many) % 64 == 0);
  delete one;
  delete[] many;
  CHECK(allocations == 2);
}

TEST_CASE("hil loop: no cycle allocates (counting operator new)") {
  rtmor::test::RigFixture<2000> f;
  f.config.releases = 20000;            // ends at the safe stop (cycle 300 + the ramp)
  f.config.faults.overrun_cycle = 100;  // exercise the overrun path too
  f.config.faults.overrun_count = 2;
  f.config.faults.overrun_extra = 1'000'000;
  rtmor::rt::FaultPlan nan;
  nan.nan_cycle = 300;  // and the trip and ramp path
  rtmor::rt::FaultInjectingForceSensor force(f.rig, nan);
  rtmor::rt::SpscRing<rtmor::rt::CycleRecord> ring(1024);
  class NullSink final : public rtmor::rt::LogSink {
    void write(const rtmor::rt::CycleRecord&) override {}
  } sink;
  rtmor::rt::LogWriter writer(ring, sink);
  auto loop = f.loop_reading(force, &ring);

  counting = true;
  allocations = 0;
  const auto result = loop.run();
  counting = false;
  writer.stop();
  CHECK(result.stopped_safely);
  CHECK(loop.monitor().overruns() == 2);
  REQUIRE(loop.safety().trip_count() == 1);
  CHECK(loop.safety().trip_at(0).cause == rtmor::rt::TripCause::force_not_finite);
  CHECK(result.cycles == 300 + loop.safety().ramp_cycles());
  CHECK(allocations == 0);
}
