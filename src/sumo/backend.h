#pragma once
// The subset of the TraCI API teleopsim uses, behind one interface with two implementations
// compiled from the same source (backend_impl.inc):
//  - libsumo: SUMO in-process (the default; fast; no GUI);
//  - libtraci: a separate sumo / sumo-gui process driven over TraCI (for the live --gui view).
// libsumo and libtraci share their headers and differ by namespace (LIBSUMO_NAMESPACE), so
// each implementation lives in its own translation unit. Data types (TraCIConnection,
// TraCILink, TraCIException) are in namespace libsumo for both.
//
// Every method may throw libsumo::TraCIException (recoverable) or, for libtraci, an
// exception when the connection to the SUMO process is lost.
#include <libsumo/TraCIDefs.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace teleopsim::sumo {

// The traffic-light calls, on their own so signal pre-emption (sumo/signal_preemption.h) can
// be driven by a test double as well as by SUMO.
class TrafficLightApi {
 public:
  virtual ~TrafficLightApi() = default;
  virtual std::vector<std::string> TlsIDs() = 0;
  virtual std::vector<std::vector<libsumo::TraCILink>> TlsLinks(const std::string& tls) = 0;
  virtual std::string TlsProgram(const std::string& tls) = 0;
  virtual std::string TlsState(const std::string& tls) = 0;
  virtual void TlsSetState(const std::string& tls, const std::string& state) = 0;
  virtual void TlsSetProgram(const std::string& tls, const std::string& program) = 0;
};

class Backend : public TrafficLightApi {
 public:
  virtual const char* Name() const = 0;
  // Starts the simulation with SUMO command-line arguments (without the program name).
  virtual void Load(const std::vector<std::string>& args) = 0;
  virtual void Close() = 0;
  virtual void Step() = 0;
  virtual double Time() = 0;
  virtual std::vector<std::string> ArrivedIDs() = 0;
  // Network.
  virtual std::vector<std::string> LaneIDs() = 0;
  virtual std::string LaneEdge(const std::string& lane) = 0;
  virtual std::vector<std::pair<double, double>> LaneShape(const std::string& lane) = 0;
  virtual double LaneWidth(const std::string& lane) = 0;
  virtual std::vector<libsumo::TraCIConnection> LaneLinks(const std::string& lane) = 0;
  virtual std::vector<std::string> LaneAllowed(const std::string& lane) = 0;     // vClasses; empty = all
  virtual std::vector<std::string> LaneDisallowed(const std::string& lane) = 0;  // vClasses
  virtual std::vector<std::string> EdgeIDs() = 0;
  virtual int EdgeLaneNumber(const std::string& edge) = 0;
  virtual std::string EdgeStreetName(const std::string& edge) = 0;  // OSM name; "" if none
  // SUMO's own router (Simulation::findRoute) for a vehicle type: the edges from `from` to
  // `to`, empty if `to` cannot be reached.
  virtual std::vector<std::string> FindRoute(const std::string& from, const std::string& to,
                                             const std::string& vtype) = 0;
  virtual std::vector<std::string> JunctionIDs() = 0;
  virtual std::vector<std::pair<double, double>> JunctionShape(const std::string& junction) = 0;
  // Traffic lights: TrafficLightApi.
  // Vehicles.
  virtual void AddVehicleType(const std::string& type, double length_m, double width_m,
                              double max_speed_mps) = 0;
  virtual void AddRoute(const std::string& route, const std::vector<std::string>& edges) = 0;
  // Adds a remote-controlled vehicle: SUMO's speed checks and lane changes off.
  virtual void AddControlledVehicle(const std::string& id, const std::string& route, const std::string& type,
                                    int lane, double pos_m) = 0;
  virtual void MoveToXY(const std::string& id, double x, double y, double angle_deg, int keep_route) = 0;
  virtual void RemoveVehicle(const std::string& id) = 0;
  virtual std::vector<std::string> VehicleIDs() = 0;
  virtual double VehicleLength(const std::string& id) = 0;
  virtual double VehicleWidth(const std::string& id) = 0;
  virtual std::pair<double, double> VehiclePosition(const std::string& id) = 0;
  virtual double VehicleAngle(const std::string& id) = 0;
  virtual double VehicleSpeed(const std::string& id) = 0;
  virtual std::vector<std::string> VehicleRoute(const std::string& id) = 0;
  virtual std::string VehicleRoad(const std::string& id) = 0;
  virtual void SetVehicleRoute(const std::string& id, const std::vector<std::string>& edges) = 0;
  // Perception (what the ego's camera shows; sumo/perception.h).
  virtual std::vector<libsumo::TraCINextTLSData> VehicleNextTLS(const std::string& id) = 0;
  virtual double VehicleLanePosition(const std::string& id) = 0;
  virtual std::vector<std::string> LaneVehicleIDs(const std::string& lane) = 0;
  virtual double LaneLength(const std::string& lane) = 0;
  // Incoming lanes whose links have right of way over the connection from -> to.
  virtual std::vector<std::string> LaneFoes(const std::string& from, const std::string& to) = 0;
  // Junction-internal lanes crossing the internal lane `lane`.
  virtual std::vector<std::string> LaneInternalFoes(const std::string& lane) = 0;
  virtual std::vector<std::string> PersonIDs() = 0;
  virtual std::pair<double, double> PersonPosition(const std::string& id) = 0;
  virtual double PersonAngle(const std::string& id) = 0;
  virtual double PersonSpeed(const std::string& id) = 0;
  virtual double PersonLength(const std::string& id) = 0;
  virtual double PersonWidth(const std::string& id) = 0;
  // Scripted events (sumo/scripted_events.h): a background vehicle's deceleration limits
  // [m/s^2] (its vType's decel / emergencyDecel; setting one gives the vehicle its own type
  // copy), and Vehicle::setSpeed: a speed SUMO drives towards within the decel / accel limits
  // and then holds, or -1 to hand the speed back to SUMO's car following.
  virtual double VehicleDecel(const std::string& id) = 0;
  virtual double VehicleEmergencyDecel(const std::string& id) = 0;
  virtual void SetVehicleDecel(const std::string& id, double decel_mps2) = 0;
  virtual void SetVehicleEmergencyDecel(const std::string& id, double decel_mps2) = 0;
  virtual void SetVehicleSpeed(const std::string& id, double speed_mps) = 0;
  // Vehicle::setSpeedMode: the bit set of SUMO's own checks for a vehicle (0 none, 31 all).
  virtual void SetVehicleSpeedMode(const std::string& id, int mode) = 0;
};

// libsumo in this process.
std::unique_ptr<Backend> MakeLibsumoBackend();
// libtraci: Load() launches `binary` (e.g. "sumo-gui") with the arguments and connects.
std::unique_ptr<Backend> MakeLibtraciBackend(const std::string& binary);

}  // namespace teleopsim::sumo
