#include "vehicle/single_track.h"

#include <set>
#include <vector>

#include "common/errors.h"
#include "vehicle/param_file.h"

namespace teleopsim::vehicle {
namespace {

using param_file::kInf;
using ScalarField = param_file::ScalarField<SingleTrackParams>;

// The physical parameters: every file must give them.
const std::vector<ScalarField>& RequiredFields() {
  static const std::vector<ScalarField> fields = {
      {"m", &SingleTrackParams::m, 0, false, kInf},
      {"Iz", &SingleTrackParams::Iz, 0, false, kInf},
      {"lf", &SingleTrackParams::lf, 0, false, kInf},
      {"lr", &SingleTrackParams::lr, 0, false, kInf},
      {"C_alpha_f", &SingleTrackParams::C_alpha_f, 0, false, kInf},
      {"C_alpha_r", &SingleTrackParams::C_alpha_r, 0, false, kInf},
      {"relaxation_m", &SingleTrackParams::relaxation_m, 0, false, kInf},
      {"brake_bias", &SingleTrackParams::brake_bias, 0, true, 1.0},
      {"c_aero", &SingleTrackParams::c_aero, 0, true, kInf},
      {"f_roll", &SingleTrackParams::f_roll, 0, true, 0.5},  // same bound as VehicleParams
      {"g", &SingleTrackParams::g, 0, false, kInf},
  };
  return fields;
}

// The numerical guards (single_track.h, "Smoothing"): a file may override them.
const std::vector<ScalarField>& OptionalFields() {
  static const std::vector<ScalarField> fields = {
      {"v_floor_mps", &SingleTrackParams::v_floor_mps, 0, false, kInf},
      {"v_floor_smooth_mps", &SingleTrackParams::v_floor_smooth_mps, 0, false, kInf},
      {"accel_blend_mps2", &SingleTrackParams::accel_blend_mps2, 0, false, kInf},
      {"zeta_min", &SingleTrackParams::zeta_min, 0, false, 1.0},  // and < 1, checked below
  };
  return fields;
}

}  // namespace

void SingleTrackParams::Validate() const {
  // Programmer errors: params built in code. Files are checked by LoadSingleTrackParams
  // with InputError first, so a loaded set always passes.
  TELEOPSIM_CHECK(m > 0 && Iz > 0 && lf > 0 && lr > 0, "single-track mass/geometry must be > 0");
  TELEOPSIM_CHECK(C_alpha_f > 0 && C_alpha_r > 0, "cornering stiffness must be > 0");
  TELEOPSIM_CHECK(relaxation_m > 0, "relaxation length must be > 0");
  TELEOPSIM_CHECK(brake_bias >= 0 && brake_bias <= 1, "brake bias must be in [0, 1]");
  TELEOPSIM_CHECK(c_aero >= 0 && f_roll >= 0 && g > 0, "resistances must be >= 0, g > 0");
  TELEOPSIM_CHECK(v_floor_mps > 0 && v_floor_smooth_mps > 0, "speed floor must be > 0");
  TELEOPSIM_CHECK(accel_blend_mps2 > 0, "accel blend width must be > 0");
  TELEOPSIM_CHECK(zeta_min > 0 && zeta_min < 1, "zeta_min must be in (0, 1)");
}

SingleTrackParams LoadSingleTrackParams(const std::string& path) {
  const YAML::Node root = param_file::LoadMapping(path, "single-track parameter file");
  std::set<std::string> known;
  for (const ScalarField& f : RequiredFields()) known.insert(f.key);
  for (const ScalarField& f : OptionalFields()) known.insert(f.key);
  param_file::CheckKeys(root, known, path);

  SingleTrackParams p;
  for (const ScalarField& f : RequiredFields()) p.*(f.member) = param_file::ReadNumber(root, f.key, path);
  for (const ScalarField& f : OptionalFields()) {
    if (root[f.key]) p.*(f.member) = param_file::ReadNumber(root, f.key, path);
  }
  param_file::CheckFields(p, RequiredFields(), path);
  param_file::CheckFields(p, OptionalFields(), path);
  if (p.zeta_min >= 1.0)
    throw InputError(path, "zeta_min", "must be < 1 (got " + param_file::Num(p.zeta_min) + ")");
  p.Validate();
  return p;
}

}  // namespace teleopsim::vehicle
