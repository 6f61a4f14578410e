// Another driver on the controller's own cmd_vel topic (a teleop node, a joystick): the controller
// yields to it instead of fighting it, the way a velocity multiplexer gives teleop priority over
// navigation, but without one in the graph.
#pragma once

#include <cmath>
#include <string>

namespace explorer_controller
{
/// When a command from another publisher holds the controller silent. A command that moves the
/// robot starts (or extends) an override; a zero command only extends one that holds (a teleop
/// node that publishes zeros while nobody touches it never stops the exploration, but one that
/// sends a zero on release keeps the robot its own for `timeout` more). The override ends
/// `timeout` [s] after the last command. A timeout of 0 disables it (the controller never yields).
class CommandOverride
{
public:
  explicit CommandOverride(double timeout) : timeout_(timeout) {}

  /// A command (linear, angular) from `source` at `now` [s]. True when it starts an override.
  bool note(const std::string& source, double linear, double angular, double now)
  {
    if (!(timeout_ > 0.0) || !std::isfinite(now))
      return false;
    const bool moves = std::fabs(linear) > kStill || std::fabs(angular) > kStill;
    const bool was = active(now);
    if (!was && !moves)
      return false;
    last_ = now;
    source_ = source;
    held_ = true;
    return !was;
  }

  /// Whether the override holds at `now` [s].
  bool active(double now) const { return held_ && now - last_ <= timeout_; }

  /// True once, at the first call after an override that held has run out (for a log line).
  bool ended(double now)
  {
    if (!held_ || active(now))
      return false;
    held_ = false;
    return true;
  }

  /// The publisher of the last command that held the override.
  const std::string& source() const { return source_; }
  double timeout() const { return timeout_; }

private:
  static constexpr double kStill = 1e-3;  ///< [m/s], [rad/s]: below this a command stands still
  double timeout_;
  double last_{0.0};
  bool held_{false};
  std::string source_;
};

}  // namespace explorer_controller
