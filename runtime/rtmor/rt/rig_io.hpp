// The loop's view of the rig hardware: a force sensor (the load cell, newtons), an optional
// motion sensor (shaker displacement in metres and acceleration in m/s^2), and the shaker
// actuator (amplifier current command in amperes).
//
// Backends (paper_rig/simulated_rig.hpp, udp_rig_io.hpp) implement all three; the loop calls them
// once per cycle through these interfaces. Every call is noexcept and must not allocate, lock or
// block longer than the backend's documented timeout: the loop's deadline depends on it.
#pragma once

namespace rtmor::rt {

// The outcome of one sensor read. `stale` means no new sample arrived this cycle (the value
// is the previous one); the safety watchdog trips after too many stale cycles in a row.
enum class ReadStatus { fresh, stale, failed };

class ForceSensor {
 public:
  virtual ~ForceSensor() = default;
  virtual ReadStatus read_force(double& newtons) noexcept = 0;
};

class MotionSensor {
 public:
  virtual ~MotionSensor() = default;
  virtual ReadStatus read_motion(double& displacement_m, double& acceleration_m_s2) noexcept = 0;
};

class ShakerActuator {
 public:
  virtual ~ShakerActuator() = default;
  // Applies the current command; it holds until the next call.
  virtual void write_current(double amperes) noexcept = 0;
};

}  // namespace rtmor::rt
