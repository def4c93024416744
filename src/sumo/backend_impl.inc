// Included by backend_libsumo.cc and backend_libtraci.cc after <libsumo/libsumo.h> or
// <libsumo/libtraci.h>: the same calls, namespace libsumo or libtraci (backend.h).
// Requires BACKEND_CLASS (the class name) and BACKEND_NAME (a string) to be defined.
namespace api = LIBSUMO_NAMESPACE;

namespace {

std::vector<std::pair<double, double>> Points(const libsumo::TraCIPositionVector& v) {
  std::vector<std::pair<double, double>> out;
  out.reserve(v.value.size());
  for (const auto& p : v.value) out.emplace_back(p.x, p.y);
  return out;
}

class BACKEND_CLASS final : public teleopsim::sumo::Backend {
 public:
  const char* Name() const override { return BACKEND_NAME; }
  void Close() override { api::Simulation::close(); }
  void Step() override { api::Simulation::step(); }
  double Time() override { return api::Simulation::getTime(); }
  std::vector<std::string> ArrivedIDs() override { return api::Simulation::getArrivedIDList(); }
  std::vector<std::string> LaneIDs() override { return api::Lane::getIDList(); }
  std::string LaneEdge(const std::string& lane) override { return api::Lane::getEdgeID(lane); }
  std::vector<std::pair<double, double>> LaneShape(const std::string& lane) override {
    return Points(api::Lane::getShape(lane));
  }
  double LaneWidth(const std::string& lane) override { return api::Lane::getWidth(lane); }
  std::vector<libsumo::TraCIConnection> LaneLinks(const std::string& lane) override {
    return api::Lane::getLinks(lane);
  }
  std::vector<std::string> LaneAllowed(const std::string& lane) override { return api::Lane::getAllowed(lane); }
  std::vector<std::string> LaneDisallowed(const std::string& lane) override {
    return api::Lane::getDisallowed(lane);
  }
  std::vector<std::string> EdgeIDs() override { return api::Edge::getIDList(); }
  std::string EdgeStreetName(const std::string& edge) override { return api::Edge::getStreetName(edge); }
  std::vector<std::string> FindRoute(const std::string& from, const std::string& to,
                                     const std::string& vtype) override {
    return api::Simulation::findRoute(from, to, vtype).edges;
  }
  int EdgeLaneNumber(const std::string& edge) override { return api::Edge::getLaneNumber(edge); }
  std::vector<std::string> JunctionIDs() override { return api::Junction::getIDList(); }
  std::vector<std::pair<double, double>> JunctionShape(const std::string& j) override {
    return Points(api::Junction::getShape(j));
  }
  std::vector<std::string> TlsIDs() override { return api::TrafficLight::getIDList(); }
  std::vector<std::vector<libsumo::TraCILink>> TlsLinks(const std::string& tls) override {
    return api::TrafficLight::getControlledLinks(tls);
  }
  std::string TlsProgram(const std::string& tls) override { return api::TrafficLight::getProgram(tls); }
  std::string TlsState(const std::string& tls) override { return api::TrafficLight::getRedYellowGreenState(tls); }
  void TlsSetState(const std::string& tls, const std::string& s) override {
    api::TrafficLight::setRedYellowGreenState(tls, s);
  }
  void TlsSetProgram(const std::string& tls, const std::string& p) override { api::TrafficLight::setProgram(tls, p); }
  void AddVehicleType(const std::string& type, double length_m, double width_m, double max_speed_mps) override {
    api::VehicleType::copy("DEFAULT_VEHTYPE", type);
    api::VehicleType::setLength(type, length_m);
    api::VehicleType::setWidth(type, width_m);
    api::VehicleType::setMaxSpeed(type, max_speed_mps);
    api::VehicleType::setColor(type, libsumo::TraCIColor(255, 200, 0, 255));
  }
  void AddRoute(const std::string& route, const std::vector<std::string>& edges) override {
    api::Route::add(route, edges);
  }
  void AddControlledVehicle(const std::string& id, const std::string& route, const std::string& type, int lane,
                            double pos_m) override {
    api::Vehicle::add(id, route, type, "now", std::to_string(lane), std::to_string(pos_m), "0");
    api::Vehicle::setSpeedMode(id, 0);       // SUMO's own safety checks off (sumo-cosim.md)
    api::Vehicle::setLaneChangeMode(id, 0);  // no SUMO lane changes
  }
  void MoveToXY(const std::string& id, double x, double y, double angle_deg, int keep_route) override {
    api::Vehicle::moveToXY(id, "", -1, x, y, angle_deg, keep_route);
  }
  void RemoveVehicle(const std::string& id) override { api::Vehicle::remove(id); }
  std::vector<std::string> VehicleIDs() override { return api::Vehicle::getIDList(); }
  double VehicleLength(const std::string& id) override { return api::Vehicle::getLength(id); }
  double VehicleWidth(const std::string& id) override { return api::Vehicle::getWidth(id); }
  std::pair<double, double> VehiclePosition(const std::string& id) override {
    const libsumo::TraCIPosition p = api::Vehicle::getPosition(id);
    return {p.x, p.y};
  }
  double VehicleAngle(const std::string& id) override { return api::Vehicle::getAngle(id); }
  double VehicleSpeed(const std::string& id) override { return api::Vehicle::getSpeed(id); }
  std::vector<std::string> VehicleRoute(const std::string& id) override { return api::Vehicle::getRoute(id); }
  std::string VehicleRoad(const std::string& id) override { return api::Vehicle::getRoadID(id); }
  void SetVehicleRoute(const std::string& id, const std::vector<std::string>& edges) override {
    api::Vehicle::setRoute(id, edges);
  }
  std::vector<libsumo::TraCINextTLSData> VehicleNextTLS(const std::string& id) override {
    return api::Vehicle::getNextTLS(id);
  }
  double VehicleLanePosition(const std::string& id) override { return api::Vehicle::getLanePosition(id); }
  std::vector<std::string> LaneVehicleIDs(const std::string& lane) override {
    return api::Lane::getLastStepVehicleIDs(lane);
  }
  double LaneLength(const std::string& lane) override { return api::Lane::getLength(lane); }
  std::vector<std::string> LaneFoes(const std::string& from, const std::string& to) override {
    return api::Lane::getFoes(from, to);
  }
  std::vector<std::string> LaneInternalFoes(const std::string& lane) override {
    return api::Lane::getInternalFoes(lane);
  }
  std::vector<std::string> PersonIDs() override { return api::Person::getIDList(); }
  std::pair<double, double> PersonPosition(const std::string& id) override {
    const libsumo::TraCIPosition p = api::Person::getPosition(id);
    return {p.x, p.y};
  }
  double PersonAngle(const std::string& id) override { return api::Person::getAngle(id); }
  double PersonSpeed(const std::string& id) override { return api::Person::getSpeed(id); }
  double PersonLength(const std::string& id) override { return api::Person::getLength(id); }
  double PersonWidth(const std::string& id) override { return api::Person::getWidth(id); }
  // Scripted events
  double VehicleDecel(const std::string& id) override { return api::Vehicle::getDecel(id); }
  double VehicleEmergencyDecel(const std::string& id) override { return api::Vehicle::getEmergencyDecel(id); }
  void SetVehicleDecel(const std::string& id, double d) override { api::Vehicle::setDecel(id, d); }
  void SetVehicleEmergencyDecel(const std::string& id, double d) override { api::Vehicle::setEmergencyDecel(id, d); }
  void SetVehicleSpeed(const std::string& id, double v) override { api::Vehicle::setSpeed(id, v); }
  void SetVehicleSpeedMode(const std::string& id, int mode) override { api::Vehicle::setSpeedMode(id, mode); }
  BACKEND_EXTRA
};

}  // namespace
