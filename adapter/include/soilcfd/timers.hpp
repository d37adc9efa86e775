#pragma once
// Wall-clock accounting by phase, printed as a breakdown at the end of a run.
// Phases are named once here so every run reports the same table.
#include <array>
#include <chrono>
#include <string>

namespace soilcfd {

enum class Phase { DEM, CFD, Locate, VoidFraction, Forces, Exchange, Output, Count };

class Timers {
 public:
  class Scope {
   public:
    Scope(Timers& t, Phase p) : t_(t), p_(p), start_(std::chrono::steady_clock::now()) {}
    ~Scope() { t_.add(p_, std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count()); }
    Scope(const Scope&) = delete;
    Scope& operator=(const Scope&) = delete;

   private:
    Timers& t_;
    Phase p_;
    std::chrono::steady_clock::time_point start_;
  };

  void add(Phase p, double seconds) { seconds_[static_cast<int>(p)] += seconds; }
  double seconds(Phase p) const { return seconds_[static_cast<int>(p)]; }
  static const char* name(Phase p);
  // A table with seconds and percent of `wallSeconds`, one phase per line.
  std::string breakdown(double wallSeconds) const;

 private:
  std::array<double, static_cast<int>(Phase::Count)> seconds_{};
};

}  // namespace soilcfd
