#include "src/sumo/scripted_events.h"

#include <algorithm>
#include <cctype>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>

#include "src/sumo/backend.h"

namespace teleopsim::sumo {

const char* ScriptedActionName(ScriptedEvent::Action a) {
  switch (a) {
    case ScriptedEvent::Action::kBrake:
      return "brake";
    case ScriptedEvent::Action::kRelease:
      return "release";
  }
  return "unknown";
}

namespace {

std::string ReadWithoutComments(const std::string& file) {
  std::ifstream in(file);
  if (!in) return "";
  std::ostringstream ss;
  ss << in.rdbuf();
  std::string text = ss.str();
  for (std::size_t a = text.find("<!--"); a != std::string::npos; a = text.find("<!--", a)) {
    const std::size_t b = text.find("-->", a);
    text.erase(a, b == std::string::npos ? std::string::npos : b + 3 - a);
  }
  return text;
}

bool AllDigits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
}

}  // namespace

bool DemandDefinesVehicle(const std::vector<std::string>& demand_files, const std::string& id) {
  // <vehicle ... id="X" ...>, <trip ...>, <flow ...>: the element name, then any attributes
  // before id (no '>' in between). Ids in SUMO files carry no quotes.
  static const std::regex kElement(R"(<(vehicle|trip|flow)\b[^>]*?\bid\s*=\s*["']([^"']*)["'])");
  const std::size_t dot = id.rfind('.');
  const bool flow_form = dot != std::string::npos && AllDigits(id.substr(dot + 1));
  const std::string flow_id = flow_form ? id.substr(0, dot) : "";
  for (const std::string& file : demand_files) {
    const std::string text = ReadWithoutComments(file);
    for (auto it = std::sregex_iterator(text.begin(), text.end(), kElement); it != std::sregex_iterator();
         ++it) {
      const std::string element = (*it)[1], value = (*it)[2];
      if (element == "flow") {
        if (flow_form && value == flow_id) return true;
      } else if (value == id) {
        return true;
      }
    }
  }
  return false;
}

ScriptedEvents::ScriptedEvents(std::vector<ScriptedEvent> events, std::string source_file, double step_s)
    : events_(std::move(events)),
      done_(events_.size(), false),
      source_file_(std::move(source_file)),
      step_s_(step_s) {}

void ScriptedEvents::Update(Backend& api, double sumo_time_s) {
  if (events_.empty()) return;
  if (!started_) {
    started_ = true;
    t0_ = sumo_time_s + step_s_;  // this call is Start()'s step, one before the run's t = 0
  }
  const double t = sumo_time_s - t0_;
  // Half a step of slack: at_s = 20 with 0.02 s steps fires on the step at t = 20.00, not one
  // later because the sum of 1001 steps came out as 19.9999999.
  const double due = t + 0.5 * step_s_;
  std::vector<std::string> present;
  bool have_present = false;
  for (std::size_t i = 0; i < events_.size(); ++i) {
    if (done_[i] || events_[i].at_s > due) continue;
    done_[i] = true;
    if (!have_present) {
      try {
        present = api.VehicleIDs();
      } catch (const std::exception& e) {
        Warn(i, t, std::string("SUMO could not list its vehicles: ") + e.what());
        continue;
      }
      have_present = true;
    }
    if (std::find(present.begin(), present.end(), events_[i].vehicle) == present.end()) {
      Warn(i, t,
           "vehicle '" + events_[i].vehicle + "' is not in the SUMO network (not departed yet, or arrived)");
      continue;
    }
    try {
      Apply(api, i);
    } catch (const std::exception& e) {
      Warn(i, t, std::string("SUMO rejected the event: ") + e.what());
    }
  }
}

void ScriptedEvents::Apply(Backend& api, std::size_t i) {
  const ScriptedEvent& e = events_[i];
  switch (e.action) {
    case ScriptedEvent::Action::kBrake: {
      auto it = original_decel_.find(e.vehicle);
      if (it == original_decel_.end())
        it = original_decel_
                 .emplace(e.vehicle,
                          std::make_pair(api.VehicleDecel(e.vehicle), api.VehicleEmergencyDecel(e.vehicle)))
                 .first;
      // SUMO warns (and may clip) when decel exceeds emergencyDecel: raise the latter first.
      if (e.decel_mps2 > api.VehicleEmergencyDecel(e.vehicle))
        api.SetVehicleEmergencyDecel(e.vehicle, e.decel_mps2);
      api.SetVehicleDecel(e.vehicle, e.decel_mps2);
      api.SetVehicleSpeed(e.vehicle, e.to_speed_mps);
      break;
    }
    case ScriptedEvent::Action::kRelease: {
      api.SetVehicleSpeed(e.vehicle, -1.0);  // back to SUMO's car following
      const auto it = original_decel_.find(e.vehicle);
      if (it != original_decel_.end()) {
        api.SetVehicleDecel(e.vehicle, it->second.first);
        api.SetVehicleEmergencyDecel(e.vehicle, it->second.second);
        original_decel_.erase(it);
      }
      break;
    }
  }
  ++applied_;
}

void ScriptedEvents::Warn(std::size_t i, double t_rel, const std::string& why) {
  ++skipped_;
  std::ostringstream t;
  t.precision(3);
  t << std::fixed << t_rel;
  std::cerr << "teleopsim: warning: " << (source_file_.empty() ? std::string("<input>") : source_file_)
            << ": sumo.scripted_events[" << i << "]: " << ScriptedActionName(events_[i].action)
            << " at t = " << t.str() << " s skipped: " << why << "\n";
}

}  // namespace teleopsim::sumo
