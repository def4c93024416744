#include "src/sumo/signal_preemption.h"

#include <algorithm>
#include <exception>

#include "common/errors.h"

namespace teleopsim::sumo {

namespace {

std::string EdgeOfLane(const std::string& lane_id) { return lane_id.substr(0, lane_id.rfind('_')); }

bool IsGreen(char c) { return c == 'G' || c == 'g'; }

// The signal state of one pre-emption phase (the table in the header): ego_char 0 keeps the
// ego's links green only where they were green at entry, otherwise sets them to ego_char.
std::string PhaseState(const SignalPreemption::Approach& a, char ego_char, bool others_yellow) {
  const std::size_t n = a.ego_link.size();
  std::string s(n, 'r');
  for (std::size_t k = 0; k < n; ++k) {
    const char e = k < a.entry_state.size() ? a.entry_state[k] : 'r';
    if (a.ego_link[k]) {
      s[k] = ego_char == 0 ? (IsGreen(e) ? 'G' : 'r') : ego_char;
    } else if (others_yellow && (IsGreen(e) || e == 'y' || e == 'Y')) {
      s[k] = 'y';
    }
  }
  return s;
}

}  // namespace

SignalPreemption::SignalPreemption(const Config& config, TrafficLightApi& lights,
                                   const std::vector<std::string>& route_edges,
                                   const RouteCentreLine& centre_line)
    : config_(config), lights_(&lights) {
  TELEOPSIM_CHECK(config_.distance_m >= 0 && config_.yellow_s >= 0 && config_.all_red_s >= 0,
                  "signal pre-emption distances and times must be >= 0");
  if (!config_.enabled) return;
  for (const std::string& tls : lights.TlsIDs()) {
    const auto links = lights.TlsLinks(tls);
    for (std::size_t i = 0; i + 1 < route_edges.size(); ++i) {
      Approach a;
      a.tls = tls;
      a.route_index = static_cast<int>(i);
      a.ego_link.assign(links.size(), false);
      bool onto_route = false;
      for (std::size_t k = 0; k < links.size(); ++k) {
        for (const auto& l : links[k]) {
          if (EdgeOfLane(l.fromLane) != route_edges[i]) continue;
          a.ego_link[k] = true;
          if (EdgeOfLane(l.toLane) == route_edges[i + 1]) onto_route = true;
        }
      }
      if (!onto_route) continue;
      for (const auto& p : centre_line.pieces) {
        if (p.route_index != a.route_index) continue;
        if (!p.internal) a.stop_s = p.s1;
        a.clear_s = std::max(a.clear_s, p.s1);
      }
      a.clear_s += config_.ego_length_m;
      approaches_.push_back(std::move(a));
    }
  }
  std::sort(approaches_.begin(), approaches_.end(),
            [](const Approach& a, const Approach& b) { return a.stop_s < b.stop_s; });
}

void SignalPreemption::Update(double t, double s) {
  for (auto& a : approaches_) {
    if (a.phase == Phase::kDone) continue;
    if (s >= a.clear_s) {
      if (a.phase != Phase::kIdle) lights_->TlsSetProgram(a.tls, a.program);
      a.phase = Phase::kDone;
      continue;
    }
    switch (a.phase) {
      case Phase::kIdle:
        if (s >= a.stop_s - config_.distance_m) {
          a.program = lights_->TlsProgram(a.tls);
          a.entry_state = lights_->TlsState(a.tls);
          a.t0 = t;
          a.phase = Phase::kYellow;
          ++preemptions_;
          lights_->TlsSetState(a.tls, PhaseState(a, 0, true));
        }
        break;
      case Phase::kYellow:
        if (t - a.t0 >= config_.yellow_s) {
          a.phase = Phase::kAllRed;
          lights_->TlsSetState(a.tls, PhaseState(a, 0, false));
        }
        break;
      case Phase::kAllRed:
        if (t - a.t0 >= config_.yellow_s + config_.all_red_s) {
          a.phase = Phase::kGreen;
          lights_->TlsSetState(a.tls, PhaseState(a, 'G', false));
        }
        break;
      case Phase::kGreen:
      case Phase::kDone:
        break;
    }
  }
}

void SignalPreemption::Release(bool restore_programs) {
  for (auto& a : approaches_) {
    if (restore_programs && a.phase != Phase::kIdle && a.phase != Phase::kDone) {
      try {
        lights_->TlsSetProgram(a.tls, a.program);
      } catch (const std::exception&) {
        // The simulation is failing; nothing left to restore.
      }
    }
    a.phase = Phase::kDone;
  }
}

}  // namespace teleopsim::sumo
