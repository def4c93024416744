#pragma once
// Flat parameter files (one number per key, keys spelled like the fields of a struct): the
// reading and checking that LoadVehicleParams (vehicle/params.cc) and LoadSingleTrackParams
// (vehicle/single_track.cc) share. Every failure is a teleopsim::InputError(file, key, ...).
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "common/errors.h"

namespace teleopsim::vehicle::param_file {

// A numeric field of P: its key, its member, the lower bound it must exceed (strictly,
// unless allow_equal_lo) and an inclusive upper bound (+inf when unbounded).
template <class P>
struct ScalarField {
  const char* key;
  double P::*member;
  double lo;
  bool allow_equal_lo;
  double hi;
};

inline constexpr double kInf = INFINITY;

// "%g" of v, for messages.
std::string Num(double v);

// Parses the file; it must be a YAML mapping. `what` names the file kind in the message
// for a file that cannot be opened ("cannot open <what>").
YAML::Node LoadMapping(const std::string& path, const std::string& what);

// Every key of root is a plain scalar, in `known`, and given once.
void CheckKeys(const YAML::Node& root, const std::set<std::string>& known, const std::string& path);

// root[key] as a number; "missing" if absent (call only for required keys or after
// checking root[key]).
double ReadNumber(const YAML::Node& root, const std::string& key, const std::string& path);

// Finite and within [lo, hi] (lo exclusive unless allow_equal_lo).
void CheckRange(double v, double lo, bool allow_equal_lo, double hi, const std::string& key,
                const std::string& file);

template <class P>
void CheckFields(const P& p, const std::vector<ScalarField<P>>& fields, const std::string& file) {
  for (const ScalarField<P>& f : fields) CheckRange(p.*(f.member), f.lo, f.allow_equal_lo, f.hi, f.key, file);
}

}  // namespace teleopsim::vehicle::param_file
