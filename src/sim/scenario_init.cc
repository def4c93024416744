#include "src/sim/scenario_init.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <set>
#include <sstream>

#include "common/errors.h"
#include "src/sim/simulation.h"
#include "src/sumo/backend.h"
#include "src/sumo/session.h"
#include "src/sumo/sumo_inputs.h"

namespace teleopsim::sim {
namespace fs = std::filesystem;

namespace {

constexpr double kSectionMarginM = 20.0;  // a section runs this far before and after its junction
constexpr double kTurnDeg = 30.0;         // heading change that makes a junction crossing a turn
constexpr double kUTurnDeg = 150.0;       // ... and a turnaround
constexpr double kStartM = 5.0;           // the ego's CG this far along the route at the start
constexpr double kEndMarginM = 15.0;      // the finish this far before the route's end
constexpr double kMaxWarmupS = 900.0;
// Reference tubes tried in turn [m] and how close to the curvature bound counts as within it
// (the smoothing's bound is soft: it lands within 1 % where the tube leaves room).
constexpr std::array<double, 5> kTubes = {0.5, 0.75, 1.0, 1.25, 1.5};
constexpr double kBoundSlack = 1.02;
const char* const kEgoClass = "passenger";

void Say(void (*progress)(const std::string&), const std::string& line) {
  if (progress) progress(line);
}

std::string Fmt(double v, int digits = 1) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

// YAML flow-sequence item: bare when safe, else double-quoted.
std::string Quote(const std::string& s) {
  const bool plain = !s.empty() &&
                     std::all_of(s.begin(), s.end(),
                                 [](char c) {
                                   return std::isalnum(static_cast<unsigned char>(c)) || c == '_' ||
                                          c == '-' || c == '.' || c == '#';
                                 }) &&
                     !std::isdigit(static_cast<unsigned char>(s[0])) && s[0] != '-' && s[0] != '#';
  if (plain) return s;
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// ":J12_3_0" -> "J12" (internal lane ids are :JUNCTION_LINK_LANE; junction ids may hold '_').
std::string JunctionOfInternalLane(const std::string& lane) {
  std::string j = lane.substr(1);
  for (int k = 0; k < 2; ++k) {
    const std::size_t u = j.rfind('_');
    if (u == std::string::npos) break;
    j = j.substr(0, u);
  }
  return j;
}

double WrapPi(double a) {
  while (a > M_PI) a -= 2 * M_PI;
  while (a < -M_PI) a += 2 * M_PI;
  return a;
}

// Heading of the centre line at arc length s, over a 2 m chord (SUMO shapes have kinks).
double HeadingAt(const sumo::RouteCentreLine& line, double s) {
  const sumo::PlanarPose a = sumo::PoseAt(line, std::max(0.0, s - 1.0));
  const sumo::PlanarPose b = sumo::PoseAt(line, std::min(line.Length(), s + 1.0));
  return std::atan2(b.y - a.y, b.x - a.x);
}

std::vector<std::string> Route(sumo::Backend& api, const InitRequest& rq) {
  std::vector<std::string> stops = {rq.from};
  stops.insert(stops.end(), rq.via.begin(), rq.via.end());
  stops.push_back(rq.to);
  std::vector<std::string> edges;
  for (std::size_t k = 0; k + 1 < stops.size(); ++k) {
    std::vector<std::string> leg;
    try {
      leg = api.FindRoute(stops[k], stops[k + 1], "DEFAULT_VEHTYPE");
    } catch (const std::exception&) {
      leg.clear();
    }
    if (leg.empty()) {
      if (stops.size() > 2 && (k + 1 < stops.size() - 1 || k > 0)) {
        const std::string& v = k + 1 < stops.size() - 1 ? stops[k + 1] : stops[k];
        throw InputError("scenario init", "--via",
                         "edge '" + v + "' is not on any route from '" + rq.from + "' to '" + rq.to +
                             "' (SUMO's router finds no way from '" + stops[k] + "' to '" + stops[k + 1] +
                             "' for a passenger car)");
      }
      throw InputError("scenario init", "--to",
                       "SUMO's router finds no route for a passenger car from '" + rq.from + "' to '" +
                           rq.to + "' (one-way streets, turn restrictions or lanes closed to cars)");
    }
    if (!edges.empty() && edges.back() == leg.front()) edges.pop_back();
    edges.insert(edges.end(), leg.begin(), leg.end());
  }
  return edges;
}

// The lanes of the route's edges that signals control (the incoming lanes of their links).
std::set<std::string> SignalledLanes(sumo::Backend& api) {
  std::set<std::string> lanes;
  for (const std::string& tls : api.TlsIDs())
    for (const auto& group : api.TlsLinks(tls))
      for (const auto& link : group) lanes.insert(link.fromLane);
  return lanes;
}

struct Crossing {
  std::string junction;
  double s_in = 0, s_out = 0;  // the junction's internal lanes on the raw centre line
  double turn_deg = 0;         // heading change, left positive
  bool signal = false, yield = false;
  std::string from_street, to_street;
};

std::vector<Crossing> Crossings(sumo::Backend& api, const sumo::RouteCentreLine& line) {
  const std::set<std::string> signalled = SignalledLanes(api);
  std::vector<Crossing> out;
  const auto& pieces = line.pieces;
  for (std::size_t i = 0; i + 1 < pieces.size(); ++i) {
    if (pieces[i].internal || !pieces[i + 1].internal) continue;
    std::size_t j = i + 1;
    while (j < pieces.size() && pieces[j].internal) ++j;
    if (j >= pieces.size()) break;
    Crossing c;
    c.junction = JunctionOfInternalLane(pieces[i + 1].lane_id);
    c.s_in = pieces[i].s1;
    c.s_out = pieces[j].s0;
    c.turn_deg = WrapPi(HeadingAt(line, c.s_out + 1.0) - HeadingAt(line, c.s_in - 1.0)) * 180.0 / M_PI;
    c.signal = signalled.count(pieces[i].lane_id) > 0;
    for (const auto& l : api.LaneLinks(pieces[i].lane_id)) {
      if (l.approachedInternal != pieces[i + 1].lane_id) continue;
      c.yield = !l.hasPrio;
    }
    c.from_street = api.EdgeStreetName(line.edges[pieces[i].route_index]);
    c.to_street = api.EdgeStreetName(line.edges[pieces[j].route_index]);
    out.push_back(c);
  }
  return out;
}

std::string ShippedVehicle() { return TELEOPSIM_SHIPPED_VEHICLE; }

// randomTrips.py + duarouter (--validate) on the net, at a stated seed; the date line that
// SUMO's tools write is dropped so the same seed gives the same file.
std::string RandomTrips(const InitRequest& rq, const std::string& out_stem) {
  const char* home = std::getenv("SUMO_HOME");
  const std::string sumo_home = home && *home ? home : TELEOPSIM_SUMO_HOME;
  const std::string script = sumo_home + "/tools/randomTrips.py";
  std::error_code ec;
  if (!fs::is_regular_file(script, ec))
    throw InputError("scenario init", "--random-trips",
                     "SUMO's randomTrips.py not found at " + script + " (install sumo-tools, set SUMO_HOME)");
  const std::string routes = out_stem + ".rou.xml", trips = out_stem + ".trips.xml",
                    log = out_stem + ".trips.log";
  std::ostringstream cmd;
  cmd << "SUMO_HOME='" << sumo_home << "' python3 '" << script << "' -n '" << rq.net_file << "' --seed "
      << rq.random_trips_seed << " -b 0 -e " << rq.random_trips_end_s << " -p " << rq.random_trips_period_s
      << " --fringe-factor 10 --min-distance 300 --vehicle-class " << kEgoClass << " --vclass " << kEgoClass
      << " --validate -o '" << trips << "' -r '" << routes << "' > '" << log << "' 2>&1";
  if (std::system(cmd.str().c_str()) != 0 || !fs::is_regular_file(routes, ec)) {
    std::ifstream in(log);
    std::string first, line;
    while (std::getline(in, line))
      if (first.empty() && line.find("rror") != std::string::npos) first = line;
    throw InputError(
        "scenario init", "--random-trips",
        "randomTrips.py failed" + (first.empty() ? std::string() : ": " + first) + " (log: " + log + ")");
  }
  // Deterministic file: drop the "generated on <date>" comment.
  std::ifstream in(routes);
  std::stringstream text;
  text << in.rdbuf();
  in.close();
  std::string s = text.str();
  // Every "generated on" comment (randomTrips' and duarouter's, which also holds absolute paths).
  for (std::size_t a = s.find("<!-- generated on"); a != std::string::npos;
       a = s.find("<!-- generated on", a)) {
    const std::size_t b = s.find("-->", a);
    if (b == std::string::npos) break;
    s.erase(a, b + 3 - a);
  }
  std::ofstream(routes) << s;
  fs::remove(trips, ec);
  fs::remove(log, ec);
  return routes;
}

// Runs SUMO alone on the demand at 1 s steps until the vehicles in the network stop growing.
std::pair<double, int> MeasureWarmup(const InitRequest& rq, const std::vector<std::string>& demand,
                                     const std::vector<std::string>& additional,
                                     const std::vector<std::string>& cfg_options) {
  if (demand.empty()) return {0.0, 0};
  std::vector<std::string> options = {"--step-length", "1", "--begin", "0"};
  options.insert(options.end(), cfg_options.begin(), cfg_options.end());
  sumo::SumoSession session(sumo::SumoFiles{rq.net_file, demand, additional}, options);
  sumo::Backend& api = session.Api();
  std::vector<int> count;  // vehicles after each second
  for (int t = 1; t <= static_cast<int>(kMaxWarmupS); ++t) {
    api.Step();
    count.push_back(static_cast<int>(api.VehicleIDs().size()));
    if (t >= 120 && t % 10 == 0) {
      const int now = count.back(), before = count[count.size() - 61];
      if (now > 0 && now <= 1.05 * before)
        return {std::ceil(t / 10.0) * 10.0, *std::max_element(count.begin(), count.end())};
    }
  }
  return {kMaxWarmupS, *std::max_element(count.begin(), count.end())};
}

std::string SectionName(const Crossing& c) {
  std::string what;
  if (std::abs(c.turn_deg) > kTurnDeg)
    what = std::string(c.turn_deg > 0 ? "left" : "right") + " turn";
  else
    what = "straight";
  what += c.signal ? ", signal" : (c.yield ? ", yield" : "");
  std::string streets;
  if (!c.from_street.empty() || !c.to_street.empty())
    streets = " (" + (c.from_street.empty() ? std::string("?") : c.from_street) +
              (c.to_street != c.from_street ? " -> " + (c.to_street.empty() ? std::string("?") : c.to_street)
                                            : "") +
              ")";
  // OSM cluster ids ("cluster_2293276823_2293276824_...") shortened to their first node.
  std::string j = c.junction;
  if (j.size() > 28) j = j.substr(0, 24) + "...";
  return what + streets + " at " + j;
}

}  // namespace

std::string PathForScenario(const std::string& path, const std::string& scenario_file) {
  const fs::path abs = fs::absolute(path).lexically_normal();
  {
    const char* env = std::getenv("SUMO_HOME");
    const fs::path h = fs::absolute(env && *env ? env : TELEOPSIM_SUMO_HOME).lexically_normal();
    const std::string hs = h.string(), as = abs.string();
    if (as.size() > hs.size() && as.compare(0, hs.size(), hs) == 0 && as[hs.size()] == '/')
      return "$SUMO_HOME" + as.substr(hs.size());
  }
  const fs::path dir = fs::absolute(scenario_file).parent_path();
  const fs::path rel = abs.lexically_relative(dir);
  const std::string r = rel.string();
  // Relative only inside one tree (a repository, a study folder): paths that meet only at the
  // root read better absolute.
  const auto root_child = [](const fs::path& p) {
    return p.begin() == p.end() ? fs::path() : *std::next(p.begin());
  };
  if (r.empty() || root_child(abs) != root_child(dir)) return abs.string();
  return r;
}

InitResult InitScenario(const InitRequest& rq_in, void (*progress)(const std::string&)) {
  InitRequest rq = rq_in;
  InitResult res;
  std::vector<std::string> cfg_options;  // <processing>/<routing> of a .sumocfg
  if (!rq.sumocfg.empty()) {
    // The same reading as the scenario loader's sumo.config: net, routes and additionals.
    const sumo::SumoConfigFile cfg = sumo::ReadSumoConfig(rq.sumocfg);
    rq.net_file = cfg.net_file;
    rq.demand_files.insert(rq.demand_files.begin(), cfg.route_files.begin(), cfg.route_files.end());
    rq.additional_files.insert(rq.additional_files.begin(), cfg.additional_files.begin(),
                               cfg.additional_files.end());
    cfg_options = cfg.options;
  }
  if (rq.net_file.empty()) throw InputError("scenario init", "--net", "give --net NET or --sumocfg CFG");
  if (rq.out_file.empty()) throw InputError("scenario init", "--out", "give the scenario file to write");
  if (!(rq.speed_kmh > 0 && rq.speed_kmh <= 150))
    throw InputError("scenario init", "--speed-kmh", "must be in (0, 150]");
  if (rq.vehicle_file.empty()) rq.vehicle_file = ShippedVehicle();
  std::error_code ec;
  if (!fs::is_regular_file(rq.vehicle_file, ec))
    throw InputError("scenario init", "--vehicle", "file not found: " + rq.vehicle_file);
  // Root elements, vehicle types defined somewhere, edges of this net (sumo/sumo_inputs.h).
  std::vector<sumo::InputFile> demand_in, additional_in;
  for (const auto& d : rq.demand_files) demand_in.push_back({d, "--demand"});
  for (const auto& a : rq.additional_files) additional_in.push_back({a, "--additional"});
  const sumo::SumoInputCheck checked = sumo::CheckSumoInputs(rq.net_file, demand_in, additional_in);
  const vehicle::VehicleParams vp = vehicle::LoadVehicleParams(rq.vehicle_file);

  Say(progress, "reading " + rq.net_file);
  Scenario sc;  // what BuildReferenceLine needs
  sc.file = rq.out_file;
  sc.route_lane = sumo::LaneChoice::Class(kEgoClass);
  sc.speed_kmh = rq.speed_kmh;
  sc.reference_method = ReferenceMethod::kTube;
  std::vector<Crossing> crossings;
  teleop::ReferencePath reference;
  {
    sumo::SumoSession session(rq.net_file, {}, {});
    sumo::Backend& api = session.Api();
    const std::vector<std::string> all = api.EdgeIDs();
    const std::set<std::string> known(all.begin(), all.end());
    int car_edges = 0;
    for (const std::string& e : all) {
      if (e.empty() || e[0] == ':') continue;
      const int n = api.EdgeLaneNumber(e);
      for (int k = 0; k < n; ++k)
        if (sumo::LaneAllows(api, e + "_" + std::to_string(k), kEgoClass)) {
          ++car_edges;
          break;
        }
    }
    if (car_edges == 0)
      throw InputError(rq.net_file, "edges", "no edge of the network allows passenger cars (the ego is one)");
    const auto check_edge = [&](const std::string& e, const std::string& option) {
      if (e.empty() || e[0] == ':' || !known.count(e))
        throw InputError("scenario init", option, "edge '" + e + "' is not in the network " + rq.net_file);
      const int n = api.EdgeLaneNumber(e);
      bool car = false;
      for (int k = 0; k < n && !car; ++k) car = sumo::LaneAllows(api, e + "_" + std::to_string(k), kEgoClass);
      if (!car)
        throw InputError("scenario init", option, "edge '" + e + "' has no lane that allows passenger cars");
    };
    check_edge(rq.from, "--from");
    check_edge(rq.to, "--to");
    for (const auto& v : rq.via) check_edge(v, "--via");
    Say(progress, "routing " + rq.from + " -> " + rq.to + " with SUMO's router");
    res.edges = Route(api, rq);
    sc.route_edges = res.edges;
    const sumo::RouteCentreLine line =
        sumo::ReadRouteCentreLine(api, res.edges, sc.route_lane, "scenario init");
    res.lanes = line.lanes;
    // The narrowest tube in which the reference turns no tighter than the car can (a junction
    // lane of 5 m radius needs the car to swing out by more than 0.5 m); kMaxTube at most.
    const double bound = ReferenceCurvatureBound(vp);
    for (double tube : kTubes) {
      sc.reference_tube_m = tube;
      reference = BuildReferenceLine(line, sc, vp);
      res.quality = teleop::MeasureReference(reference, line.points);
      res.tube_m = tube;
      if (res.quality.max_curvature <= kBoundSlack * bound) break;
    }
    crossings = Crossings(api, line);
    // Crossing ranges onto the reference's arc length (the smoothed line is a little shorter).
    for (auto& c : crossings) {
      const sumo::PlanarPose a = sumo::PoseAt(line, c.s_in), b = sumo::PoseAt(line, c.s_out);
      c.s_in = reference.Project({a.x, a.y}, c.s_in, 30.0).s;
      c.s_out = reference.Project({b.x, b.y}, c.s_out, 30.0).s;
    }
  }
  res.length_m = reference.Length();
  const double end_m = res.length_m - kEndMarginM;
  if (end_m <= kStartM + 20.0)
    throw InputError("scenario init", "--to",
                     "the route is only " + Fmt(res.length_m) + " m long; choose edges farther apart");

  // A U-turn at a junction needs a turning circle no car has (SUMO's router allows turnarounds).
  for (const auto& c : crossings)
    if (std::abs(c.turn_deg) > kUTurnDeg)
      throw InputError("scenario init", "--via",
                       "SUMO's router turns around at junction " + c.junction + " (" + Fmt(c.turn_deg, 0) +
                           " deg at " + Fmt(c.s_in, 0) +
                           " m), a U-turn the car cannot drive; pick --from/--to on the other carriageway or "
                           "give a --via that leads on");
  // Sections: junctions where the ego turns, meets a signal or yields; merged where they overlap.
  for (const auto& c : crossings) {
    if (c.signal) ++res.signals;
    if (!(std::abs(c.turn_deg) > kTurnDeg || c.signal || c.yield)) continue;
    InitSection s;
    s.id = c.junction;
    s.name = SectionName(c);
    s.kind = std::abs(c.turn_deg) > kTurnDeg ? "cornering" : "urban";
    s.start_m = std::max(kStartM, c.s_in - kSectionMarginM);
    s.end_m = std::min(end_m, c.s_out + kSectionMarginM);
    if (s.end_m <= s.start_m + 1.0) continue;
    if (!res.sections.empty() && s.start_m < res.sections.back().end_m) {
      InitSection& prev = res.sections.back();
      prev.name += "; " + s.name;
      prev.end_m = std::max(prev.end_m, s.end_m);
      if (s.kind == "cornering") prev.kind = "cornering";
      continue;
    }
    res.sections.push_back(s);
  }
  // Short ids in route order (OSM junction ids run to a hundred characters; the name keeps it).
  for (std::size_t k = 0; k < res.sections.size(); ++k) res.sections[k].id = "J" + std::to_string(k + 1);

  std::vector<std::string> demand = rq.demand_files;
  if (rq.random_trips_period_s > 0) {
    Say(progress, "generating demand: randomTrips.py -p " + Fmt(rq.random_trips_period_s, 2) + " --seed " +
                      std::to_string(rq.random_trips_seed) + " (and duarouter)");
    const fs::path out = fs::absolute(rq.out_file);
    res.random_trips_file = RandomTrips(rq, (out.parent_path() / out.stem()).string());
    demand.push_back(res.random_trips_file);
  }
  Say(progress, "measuring the warm-up (SUMO alone on the demand, 1 s steps)");
  std::tie(res.warmup_s, res.peak_vehicles) =
      MeasureWarmup(rq, demand, checked.additional_files, cfg_options);

  // The scenario text.
  std::ostringstream y;
  const std::string& out = rq.out_file;
  y << "# Written by `teleopsim scenario init` from " << PathForScenario(rq.net_file, out) << ".\n"
    << "# Route from SUMO's router: " << rq.from << " -> " << rq.to;
  for (const auto& v : rq.via) y << " via " << v;
  y << ", " << res.edges.size() << " edges, " << Fmt(res.length_m) << " m along the reference, "
    << res.signals << " signalised junction" << (res.signals == 1 ? "" : "s") << ".\n"
    << "# Lanes: the rightmost lane that allows passenger cars on each edge (route.lane: passenger);\n"
    << "# lanes per edge (start>end where the ego changes lanes along the edge):\n#  ";
  for (std::size_t i = 0; i < res.edges.size(); ++i) {
    y << " " << res.lanes.entry[i];
    if (res.lanes.exit[i] != res.lanes.entry[i]) y << ">" << res.lanes.exit[i];
  }
  y << "\n# " << res.lanes.LaneChanges() << " lane change" << (res.lanes.LaneChanges() == 1 ? "" : "s")
    << (res.lanes.LaneChanges()
            ? " (the reference blends between the lane centres over 30 m per lane, mid-edge)"
            : " (a sequence of connected lanes exists)")
    << ".\n";
  const teleop::ReferenceQuality& q = res.quality;
  y << "# Reference (method tube, " << Fmt(res.tube_m, 2) << " m): max curvature " << Fmt(q.max_curvature, 4)
    << " 1/m (radius " << Fmt(1.0 / std::max(q.max_curvature, 1e-9), 1) << " m) at "
    << Fmt(q.s_at_max_curvature, 0) << " m, max curvature jump " << Fmt(q.max_curvature_jump, 4)
    << " 1/m per sample, max curvature rate " << Fmt(q.max_curvature_rate, 4)
    << " 1/m^2,\n# max offset from the lane centre " << Fmt(q.max_offset_m, 2) << " m at "
    << Fmt(q.s_at_max_offset, 0) << " m.\n";
  if (res.tube_m > kTubes[0])
    y << "# The tube is widened to " << Fmt(res.tube_m, 2) << " m: in a " << Fmt(kTubes[0], 2)
      << " m tube the reference turned tighter than the car's turning circle allows.\n";
  else if (q.max_curvature > kBoundSlack * ReferenceCurvatureBound(vp))
    y << "# Even a " << Fmt(kTubes.back(), 2) << " m tube leaves the reference tighter than the car turns.\n";
  y << "name: " << Quote(fs::path(out).stem().string()) << "\n"
    << "description: \"" << rq.from << " to " << rq.to << " on " << fs::path(rq.net_file).filename().string()
    << "\"\nseed: 1\n\nsumo:\n";
  if (!rq.sumocfg.empty()) {
    y << "  config: " << PathForScenario(rq.sumocfg, out) << "\n";
  } else {
    y << "  net: " << PathForScenario(rq.net_file, out) << "\n";
  }
  std::vector<std::string> listed = rq.sumocfg.empty() ? rq.demand_files : std::vector<std::string>{};
  if (!res.random_trips_file.empty()) listed.push_back(res.random_trips_file);
  if (!listed.empty()) {
    y << "  demand:\n";
    for (const auto& d : listed) y << "    - " << PathForScenario(d, out) << "\n";
  }
  if (rq.sumocfg.empty() && !rq.additional_files.empty()) {
    y << "  additional:\n";
    for (const auto& a : rq.additional_files) y << "    - " << PathForScenario(a, out) << "\n";
  }
  if (!res.random_trips_file.empty())
    y << "  # demand generated: randomTrips.py --seed " << rq.random_trips_seed << " -b 0 -e "
      << rq.random_trips_end_s << " -p " << Fmt(rq.random_trips_period_s, 2)
      << " --fringe-factor 10 --min-distance 300 --vehicle-class passenger --validate\n";
  y << "  step_s: 0.02\n"
    << "  warmup_s: " << Fmt(res.warmup_s, 0)
    << "   # measured: vehicles in the network stopped growing (peak " << res.peak_vehicles << ")\n"
    << "  options: [\"--no-warnings\"]\n\n"
    << "ego:\n"
    << "  vehicle: " << PathForScenario(rq.vehicle_file, out) << "\n"
    << "  route:\n    edges: [";
  for (std::size_t i = 0; i < res.edges.size(); ++i) y << (i ? ", " : "") << Quote(res.edges[i]);
  y << "]\n    lane: passenger\n"
    << "  start_m: " << Fmt(kStartM) << "\n"
    << "  end_m: " << Fmt(end_m) << "   # the reference is " << Fmt(res.length_m) << " m long\n"
    << "  reference: {method: " << ReferenceMethodName(sc.reference_method)
    << (res.tube_m > kTubes[0] ? ", tube_m: " + Fmt(res.tube_m, 2) : std::string()) << "}\n\n"
    << "speed_kmh: " << Fmt(rq.speed_kmh) << "\n\n"
    << "operator:   # slow for bends: lateral acceleration <= 2.5 m/s^2, steer rate the bend needs\n"
    << "  curve_lateral_accel_mps2: 2.5\n\n";
  if (!res.sections.empty()) {
    y << "sections:   # one per junction where the ego turns, meets a signal or yields; +-20 m\n";
    for (const auto& s : res.sections)
      y << "  - {id: " << Quote(s.id) << ", name: " << Quote(s.name) << ", kind: " << s.kind
        << ", start_m: " << Fmt(s.start_m) << ", end_m: " << Fmt(s.end_m) << "}\n";
    y << "\n";
  }
  y << "network:   # the paper's link: 60 ms uplink, GEV(0.29, 200 ms, 9 ms) downlink\n"
    << "  uplink: {model: constant, ms: 60}\n"
    << "  downlink: {model: gev, xi: 0.29, mu_ms: 200, sigma_ms: 9}\n\n"
    << "srpt: {cost_scaling: sum}   # in city stop-and-go acados' weighting failed 15-39 NMPC updates per "
       "run "
       "(docs/nmpc.md)\n\n"
    << "end: {left_road_m: 4.0, stop_on_collision: false, max_time_s: "
    << Fmt(std::ceil((3.0 * res.length_m / (rq.speed_kmh / 3.6) + 300.0) / 10.0) * 10.0, 0)
    << "}   # record collisions, keep driving; time for signals and queues\n";
  res.yaml = y.str();
  std::ofstream f(out);
  if (!f) throw InputError("scenario init", "--out", "cannot write " + out);
  f << res.yaml;
  return res;
}

}  // namespace teleopsim::sim
