#include "rig_config.hpp"

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <functional>
#include <initializer_list>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "io/yaml_mapping.hpp"
#include "rtmor/rt/paper_rig/pid_tuning.hpp"
#include "support/errors.hpp"
#include "support/file_io.hpp"

namespace rtmor::examples {
namespace {

SourceLocation at(const std::string& file, const YAML::Mark& mark) {
  return yaml_location(file, mark);
}

// Walks one mapping: each key must be one of the handlers' and given once; a handler reads its
// value.
class Section {
 public:
  using Handler = std::function<void(const YAML::Node& value, const std::string& key)>;

  Section(const std::string& file, const std::string& name) : file_(file), name_(name) {}

  Section& on(const std::string& key, Handler handler) {
    handlers_.emplace_back(key, std::move(handler));
    return *this;
  }

  void read(const YAML::Node& node) const {
    if (!node.IsMap())
      throw InputError(at(file_, node.Mark()), "'" + name_ + "' must be a mapping of keys");
    check_unique_keys(node, file_, name_);
    for (const auto& entry : node) {
      const std::string key = entry.first.as<std::string>();
      const Handler* handler = nullptr;
      for (const auto& [known, h] : handlers_)
        if (known == key)
          handler = &h;
      if (handler == nullptr) {
        std::string allowed;
        for (const auto& [known, h] : handlers_)
          allowed += (allowed.empty() ? "" : ", ") + known;
        throw InputError(at(file_, entry.first.Mark()),
                         "unknown key '" + key + "' in " + name_ + "; expected one of: " + allowed);
      }
      (*handler)(entry.second, qualified(key));
    }
  }

 private:
  std::string qualified(const std::string& key) const {
    return name_ == "the rig file" ? key : name_ + "." + key;
  }
  std::string file_, name_;
  std::vector<std::pair<std::string, Handler>> handlers_;
};

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  double number(const YAML::Node& v, const std::string& key, double min, double max) const {
    double x = 0;
    if (!v.IsScalar() || !YAML::convert<double>::decode(v, x) || !std::isfinite(x))
      throw InputError(at(file_, v.Mark()), "'" + key + "' must be a number");
    if (x < min || x > max)
      throw InputError(at(file_, v.Mark()), "'" + key + "' must be in [" + fmt_number(min) + ", " +
                                                fmt_number(max) + "], got " + v.Scalar());
    return x;
  }
  long integer(const YAML::Node& v, const std::string& key, long min, long max) const {
    const double x = number(v, key, static_cast<double>(min), static_cast<double>(max));
    if (x != std::floor(x))
      throw InputError(at(file_, v.Mark()), "'" + key + "' must be an integer");
    return static_cast<long>(x);
  }
  bool boolean(const YAML::Node& v, const std::string& key) const {
    bool b = false;
    if (!v.IsScalar() || !YAML::convert<bool>::decode(v, b))
      throw InputError(at(file_, v.Mark()), "'" + key + "' must be true or false");
    return b;
  }
  std::string text(const YAML::Node& v, const std::string& key) const {
    if (!v.IsScalar())
      throw InputError(at(file_, v.Mark()), "'" + key + "' must be a string");
    return v.Scalar();
  }
  template <class Enum>
  Enum choice(const YAML::Node& v, const std::string& key,
              std::initializer_list<std::pair<const char*, Enum>> options) const {
    const std::string s = text(v, key);
    std::string allowed;
    for (const auto& [name, value] : options) {
      if (s == name)
        return value;
      allowed += (allowed.empty() ? "" : ", ") + std::string(name);
    }
    throw InputError(at(file_, v.Mark()),
                     "'" + key + "' is '" + s + "'; expected one of: " + allowed);
  }
  const std::string& file() const { return file_; }

 private:
  // Shortest round-trip form (1e+06, 1.7976931348623157e+308), never std::to_string's fixed
  // notation, which printed the unbounded limit DBL_MAX as 309 digits.
  static std::string fmt_number(double x) { return fmt::format("{}", x); }
  std::string file_;
};

constexpr double kBig = std::numeric_limits<double>::max();

}  // namespace

RigConfig parse_rig_config(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw InputError(at(file, e.mark), "not valid YAML: " + e.msg);
  }
  RigConfig c;
  if (root.IsNull())
    return c;
  const Reader r(file);
  using V = const YAML::Node&;
  using K = const std::string&;

  Section realtime(file, "realtime");
  realtime
      .on("mode",
          [&](V v, K k) {
            c.realtime_mode =
                r.choice<rt::RealtimeMode>(v, k,
                                           {{"strict", rt::RealtimeMode::strict},
                                            {"best-effort", rt::RealtimeMode::best_effort}});
          })
      .on("lock_memory", [&](V v, K k) { c.realtime.lock_memory = r.boolean(v, k); })
      .on("prefault_stack", [&](V v, K k) { c.realtime.prefault_stack = r.boolean(v, k); })
      .on("fifo_priority",
          [&](V v, K k) { c.realtime.fifo_priority = static_cast<int>(r.integer(v, k, 0, 99)); })
      .on("cpu", [&](V v, K k) { c.realtime.cpu = static_cast<int>(r.integer(v, k, -1, 1023)); })
      .on("timer_slack_ns",
          [&](V v, K k) { c.realtime.timer_slack_ns = r.integer(v, k, 0, 1000000); });

  std::optional<SourceLocation> manual_gain_at;  // where kp, ki or kd was first given
  std::optional<SourceLocation> tuning_at;       // where `tuning` was given
  Section controller(file, "controller");
  controller
      .on("mode",
          [&](V v, K k) {
            c.controller = r.choice<rt::ControllerMode>(
                v, k, {{"none", rt::ControllerMode::none}, {"pid", rt::ControllerMode::pid}});
          })
      .on("feedforward", [&](V v, K k) { c.feedforward = r.boolean(v, k); })
      .on("tuning",
          [&](V v, K k) {
            c.tuning = r.choice<PidTuning>(
                v, k,
                {{"manual", PidTuning::manual}, {"pole_placement", PidTuning::pole_placement}});
            tuning_at = at(file, v.Mark());
          })
      .on("bandwidth_fraction", [&](V v, K k) { c.bandwidth_fraction = r.number(v, k, 1e-3, 1.0); })
      .on("kp",
          [&](V v, K k) {
            c.kp = r.number(v, k, 0, kBig);
            manual_gain_at = manual_gain_at.value_or(at(file, v.Mark()));
          })
      .on("ki",
          [&](V v, K k) {
            c.ki = r.number(v, k, 0, kBig);
            manual_gain_at = manual_gain_at.value_or(at(file, v.Mark()));
          })
      .on("kd",
          [&](V v, K k) {
            c.kd = r.number(v, k, 0, kBig);
            manual_gain_at = manual_gain_at.value_or(at(file, v.Mark()));
          })
      .on("derivative_filter_s", [&](V v, K k) { c.derivative_filter_s = r.number(v, k, 0, 10); })
      .on("output_limit_a", [&](V v, K k) { c.output_limit_a = r.number(v, k, 0, kBig); });

  Section limits(file, "limits");
  limits
      .on("max_displacement_m",
          [&](V v, K k) { c.limits.max_displacement_m = r.number(v, k, 0, kBig); })
      .on("max_force_n", [&](V v, K k) { c.limits.max_force_n = r.number(v, k, 0, kBig); })
      .on("max_command_a", [&](V v, K k) { c.limits.max_command_a = r.number(v, k, 0, kBig); })
      .on("max_command_rate_a_s",
          [&](V v, K k) { c.limits.max_command_rate_a_s = r.number(v, k, 0, kBig); })
      .on("watchdog_cycles",
          [&](V v, K k) {
            c.limits.watchdog_cycles = static_cast<std::uint32_t>(r.integer(v, k, 0, 1000000));
          })
      .on("ramp_time_s", [&](V v, K k) { c.limits.ramp_time_s = r.number(v, k, 0, 60); });

  Section overrun(file, "overrun_policy");
  overrun
      .on("max_consecutive",
          [&](V v, K k) {
            c.overrun.max_consecutive = static_cast<std::uint32_t>(r.integer(v, k, 0, 1000000));
          })
      .on("max_in_window",
          [&](V v, K k) {
            c.overrun.max_in_window = static_cast<std::uint32_t>(r.integer(v, k, 0, 1000000));
          })
      .on("window_s",
          [&](V v, K k) { c.overrun.window = rt::from_seconds(r.number(v, k, 0, 3600)); })
      .on("grace_s",
          [&](V v, K k) { c.overrun.grace = rt::from_seconds(r.number(v, k, 0, 3600)); });

  auto& sh = c.simulated.shaker;
  Section shaker(file, "backend.simulated.shaker");
  shaker.on("moving_mass_kg", [&](V v, K k) { sh.moving_mass_kg = r.number(v, k, 1e-6, kBig); })
      .on("damping_n_s_m", [&](V v, K k) { sh.damping_n_s_m = r.number(v, k, 0, kBig); })
      .on("stiffness_n_m", [&](V v, K k) { sh.stiffness_n_m = r.number(v, k, 0, kBig); })
      .on("force_constant_n_a",
          [&](V v, K k) { sh.force_constant_n_a = r.number(v, k, 1e-9, kBig); })
      .on("max_current_a", [&](V v, K k) { sh.max_current_a = r.number(v, k, 0, kBig); })
      .on("max_force_n", [&](V v, K k) { sh.max_force_n = r.number(v, k, 0, kBig); })
      .on("max_stroke_m", [&](V v, K k) { sh.max_stroke_m = r.number(v, k, 0, kBig); });
  auto& st = c.simulated.strut;
  Section strut(file, "backend.simulated.strut");
  strut.on("preload_n", [&](V v, K k) { st.preload_n = r.number(v, k, -kBig, kBig); })
      .on("friction_n", [&](V v, K k) { st.friction_n = r.number(v, k, 0, kBig); })
      .on("smoothing_velocity_m_s",
          [&](V v, K k) { st.smoothing_velocity_m_s = r.number(v, k, 1e-9, kBig); })
      .on("damping_n_s_m", [&](V v, K k) { st.damping_n_s_m = r.number(v, k, 0, kBig); })
      .on("stiffness_n_m", [&](V v, K k) { st.stiffness_n_m = r.number(v, k, 0, kBig); });
  auto& lc = c.simulated.load_cell;
  Section load_cell(file, "backend.simulated.load_cell");
  load_cell.on("bias_n", [&](V v, K k) { lc.bias_n = r.number(v, k, -kBig, kBig); })
      .on("noise_std_n", [&](V v, K k) { lc.noise_std_n = r.number(v, k, 0, kBig); })
      .on("seed",
          [&](V v, K k) { lc.seed = static_cast<std::uint64_t>(r.integer(v, k, 0, 1L << 52)); });
  Section simulated(file, "backend.simulated");
  simulated.on("shaker", [&](V v, K) { shaker.read(v); })
      .on("strut", [&](V v, K) { strut.read(v); })
      .on("load_cell", [&](V v, K) { load_cell.read(v); })
      .on("substeps",
          [&](V v, K k) { c.simulated.substeps = static_cast<int>(r.integer(v, k, 10, 10000)); });
  Section udp(file, "backend.udp");
  udp.on("host", [&](V v, K k) { c.udp.target_host = r.text(v, k); })
      .on("port",
          [&](V v, K k) {
            c.udp.target_port = static_cast<std::uint16_t>(r.integer(v, k, 1, 65535));
          })
      .on("local_port",
          [&](V v, K k) {
            c.udp.local_port = static_cast<std::uint16_t>(r.integer(v, k, 0, 65535));
          })
      .on("timeout_s",
          [&](V v, K k) { c.udp.receive_timeout = rt::from_seconds(r.number(v, k, 0, 1)); });
  Section backend(file, "backend");
  backend
      .on("kind",
          [&](V v, K k) {
            c.backend =
                r.choice<Backend>(v, k, {{"simulated", Backend::simulated}, {"udp", Backend::udp}});
          })
      .on("simulated", [&](V v, K) { simulated.read(v); })
      .on("udp", [&](V v, K) { udp.read(v); });

  Section excitation(file, "excitation");
  excitation
      .on("amplitude_n", [&](V v, K k) { c.excitation_amplitude_n = r.number(v, k, -kBig, kBig); })
      .on("frequency_hz", [&](V v, K k) { c.excitation_frequency_hz = r.number(v, k, 0, 1e5); });

  Section log(file, "log");
  log.on("path", [&](V v, K k) { c.log_path = r.text(v, k); })
      .on("format",
          [&](V v, K k) {
            c.log_format =
                r.choice<LogFormat>(v, k, {{"csv", LogFormat::csv}, {"binary", LogFormat::binary}});
          })
      .on("capacity", [&](V v, K k) {
        c.log_capacity = static_cast<std::size_t>(r.integer(v, k, 2, 1L << 26));
      });

  Section top(file, "the rig file");
  top.on("rate_hz", [&](V v, K k) { c.rate_hz = r.number(v, k, 1, 100000); })
      .on("duration_s", [&](V v, K k) { c.duration_s = r.number(v, k, 0, 1e6); })
      .on("realtime", [&](V v, K) { realtime.read(v); })
      .on("controller", [&](V v, K) { controller.read(v); })
      .on("limits", [&](V v, K) { limits.read(v); })
      .on("overrun_policy", [&](V v, K) { overrun.read(v); })
      .on("backend", [&](V v, K) { backend.read(v); })
      .on("excitation", [&](V v, K) { excitation.read(v); })
      .on("log", [&](V v, K) { log.read(v); });
  top.read(root);
  if (tuning_at && c.tuning == PidTuning::pole_placement && manual_gain_at) {
    throw InputError(*manual_gain_at,
                     "kp, ki and kd are computed with 'tuning: pole_placement'; remove them, or "
                     "use 'tuning: manual'");
  }
  if (tuning_at && c.tuning == PidTuning::manual && !manual_gain_at) {
    throw InputError(*tuning_at,
                     "'tuning: manual' needs the gains: give kp, ki and/or kd (an omitted one "
                     "is 0), or remove 'tuning' for pole placement");
  }
  if (manual_gain_at)
    c.tuning = PidTuning::manual;  // gains written without `tuning` are meant as written
  return c;
}

rt::HilLoopConfig make_loop_config(const RigConfig& config, double period_s) {
  rt::HilLoopConfig loop;
  loop.period = rt::from_seconds(period_s);
  loop.releases = static_cast<std::uint64_t>(std::llround(config.duration_s / period_s));
  loop.limits = config.limits;
  loop.overrun = config.overrun;
  return loop;
}

rt::ShakerControllerConfig make_controller_config(const RigConfig& config, double period_s) {
  rt::ShakerControllerConfig controller;
  controller.mode = config.controller;
  controller.feedforward = config.feedforward;
  const double tf = config.derivative_filter_s.value_or(period_s);
  const double limit = config.output_limit_a.value_or(config.limits.max_command_a);
  if (config.tuning == PidTuning::manual) {
    controller.pid = rt::PidGains{config.kp, config.ki, config.kd, tf, -limit, limit};
  } else if (config.bandwidth_fraction != RigConfig{}.bandwidth_fraction ||
             config.derivative_filter_s || config.output_limit_a) {
    controller.pid = rt::pid_gains_by_pole_placement(
        config.simulated.shaker, rt::bandwidth_for_period(period_s, config.bandwidth_fraction), tf,
        limit);
  }  // else unset: the runtime's default_pid_gains for this period
  controller.shaker = config.simulated.shaker;
  return controller;
}

RigConfig load_rig_config(const std::string& path) {
  return parse_rig_config(read_file_bytes(path), path);
}

}  // namespace rtmor::examples
