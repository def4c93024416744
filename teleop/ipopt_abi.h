// The part of Ipopt 3.11.9's algorithm interface that a custom augmented-system (KKT) solver
// needs, declared here because the Debian package (coinor-libipopt-dev 3.11.9) installs only
// the user-level headers: IpAugSystemSolver.hpp, IpAlgStrategy.hpp, IpAlgBuilder.hpp and
// IpTripletHelper.hpp are not shipped, while libipopt.so exports everything behind them
// (AlgorithmBuilder(SmartPtr<AugSystemSolver>), IpoptApplication::OptimizeNLP(nlp,
// builder), TripletHelper::*; `nm -DC /usr/lib/libipopt.so.1`).
//
// These declarations are ours, written to be layout-compatible with that library:
// - the virtual-function order of AugSystemSolver was read from libipopt's vtable of
//   StdAugSystemSolver (`readelf -rW`): two destructors, InitializeImpl, Solve, MultiSolve,
//   NumberOfNegEVals, ProvidesInertia, IncreaseQuality;
// - AlgorithmStrategyObject keeps the Journalist / IpoptNLP / IpoptData /
//   IpoptCalculatedQuantities pointers and a flag, which libipopt's inline Initialize()
//   writes before it calls InitializeImpl();
// - ESymSolverStatus keeps Ipopt's order of values.
// They are used only when cmake/IpoptAbiProbe.cmake proved them at configure time against
// the libipopt being linked (TELEOPSIM_IPOPT_ABI=1, compile definition of teleopsim_teleop;
// TELEOPSIM_IPOPT_CUSTOM_KKT below); otherwise Ipopt keeps its own MUMPS path. docs/nmpc.md,
// "Structured KKT solver", says why.
#pragma once

#ifndef TELEOPSIM_IPOPT_ABI
#error "TELEOPSIM_IPOPT_ABI (0 or 1) comes from cmake/IpoptAbiProbe.cmake via teleopsim_teleop"
#endif

#if TELEOPSIM_IPOPT_ABI
#define TELEOPSIM_IPOPT_CUSTOM_KKT 1
#else
#define TELEOPSIM_IPOPT_CUSTOM_KKT 0
#endif

#if TELEOPSIM_IPOPT_CUSTOM_KKT

#include <coin/IpIpoptCalculatedQuantities.hpp>
#include <coin/IpIpoptData.hpp>
#include <coin/IpIpoptNLP.hpp>
#include <coin/IpJournalist.hpp>
#include <coin/IpMatrix.hpp>
#include <coin/IpNLP.hpp>
#include <coin/IpOptionsList.hpp>
#include <coin/IpSmartPtr.hpp>
#include <coin/IpSymMatrix.hpp>
#include <coin/IpVector.hpp>
#include <string>
#include <vector>

namespace Ipopt {

enum ESymSolverStatus {
  SYMSOLVER_SUCCESS,
  SYMSOLVER_SINGULAR,
  SYMSOLVER_WRONG_INERTIA,
  SYMSOLVER_CALL_AGAIN,
  SYMSOLVER_FATAL_ERROR
};

class AlgorithmStrategyObject : public ReferencedObject {
 public:
  AlgorithmStrategyObject() = default;
  ~AlgorithmStrategyObject() override = default;
  AlgorithmStrategyObject(const AlgorithmStrategyObject&) = delete;
  AlgorithmStrategyObject& operator=(const AlgorithmStrategyObject&) = delete;

 protected:
  virtual bool InitializeImpl(const OptionsList& options, const std::string& prefix) = 0;
  const Journalist* JournalistOrNull() const { return GetRawPtr(jnlst_); }

 private:
  // Written by libipopt's (inline) AlgorithmStrategyObject::Initialize.
  SmartPtr<const Journalist> jnlst_;
  SmartPtr<IpoptNLP> ip_nlp_;
  SmartPtr<IpoptData> ip_data_;
  SmartPtr<IpoptCalculatedQuantities> ip_cq_;
  bool initialize_called_ = false;
};

// Solves  [ W + D_x + delta_x I   0                 J_c^T           J_d^T          ] [x]   [rhs_x]
//         [ 0                     D_s + delta_s I   0               -I             ] [s] = [rhs_s]
//         [ J_c                   0                 D_c - delta_c I  0              ] [c]   [rhs_c]
//         [ J_d                   -I                0               D_d - delta_d I] [d]   [rhs_d]
// (null vector pointers stand for zero).
class AugSystemSolver : public AlgorithmStrategyObject {
 public:
  AugSystemSolver() = default;
  ~AugSystemSolver() override = default;

  bool InitializeImpl(const OptionsList& options, const std::string& prefix) override = 0;

  virtual ESymSolverStatus Solve(const SymMatrix* W, Number W_factor, const Vector* D_x, Number delta_x,
                                 const Vector* D_s, Number delta_s, const Matrix* J_c, const Vector* D_c,
                                 Number delta_c, const Matrix* J_d, const Vector* D_d, Number delta_d,
                                 const Vector& rhs_x, const Vector& rhs_s, const Vector& rhs_c,
                                 const Vector& rhs_d, Vector& sol_x, Vector& sol_s, Vector& sol_c,
                                 Vector& sol_d, bool check_NegEVals, Index numberOfNegEVals) = 0;

  // One right-hand side after the other (the implementation keeps its factorisation).
  virtual ESymSolverStatus MultiSolve(
      const SymMatrix* W, Number W_factor, const Vector* D_x, Number delta_x, const Vector* D_s,
      Number delta_s, const Matrix* J_c, const Vector* D_c, Number delta_c, const Matrix* J_d,
      const Vector* D_d, Number delta_d, std::vector<SmartPtr<const Vector> >& rhs_xV,
      std::vector<SmartPtr<const Vector> >& rhs_sV, std::vector<SmartPtr<const Vector> >& rhs_cV,
      std::vector<SmartPtr<const Vector> >& rhs_dV, std::vector<SmartPtr<Vector> >& sol_xV,
      std::vector<SmartPtr<Vector> >& sol_sV, std::vector<SmartPtr<Vector> >& sol_cV,
      std::vector<SmartPtr<Vector> >& sol_dV, bool check_NegEVals, Index numberOfNegEVals) {
    ESymSolverStatus st = SYMSOLVER_SUCCESS;
    for (std::size_t i = 0; i < rhs_xV.size() && st == SYMSOLVER_SUCCESS; ++i)
      st = Solve(W, W_factor, D_x, delta_x, D_s, delta_s, J_c, D_c, delta_c, J_d, D_d, delta_d, *rhs_xV[i],
                 *rhs_sV[i], *rhs_cV[i], *rhs_dV[i], *sol_xV[i], *sol_sV[i], *sol_cV[i], *sol_dV[i],
                 check_NegEVals, numberOfNegEVals);
    return st;
  }

  virtual Index NumberOfNegEVals() const = 0;
  virtual bool ProvidesInertia() const = 0;
  virtual bool IncreaseQuality() = 0;
};

class IpoptAlgorithm;

// Builds Ipopt's algorithm; with linear_solver = custom it uses the given AugSystemSolver.
class AlgorithmBuilder : public ReferencedObject {
 public:
  explicit AlgorithmBuilder(SmartPtr<AugSystemSolver> custom_solver = nullptr);  // in libipopt
  ~AlgorithmBuilder() override {}
  virtual void BuildIpoptObjects(const Journalist& jnlst, const OptionsList& options,
                                 const std::string& prefix, const SmartPtr<NLP>& nlp,
                                 SmartPtr<IpoptNLP>& ip_nlp, SmartPtr<IpoptData>& ip_data,
                                 SmartPtr<IpoptCalculatedQuantities>& ip_cq);
  virtual SmartPtr<IpoptAlgorithm> BuildBasicAlgorithm(const Journalist& jnlst, const OptionsList& options,
                                                       const std::string& prefix);
  AlgorithmBuilder(const AlgorithmBuilder&) = delete;
  AlgorithmBuilder& operator=(const AlgorithmBuilder&) = delete;

 private:
  SmartPtr<AugSystemSolver> custom_solver_;
};

// Triplet (1-based row, column, value) view of any Ipopt matrix and dense access to vectors.
class TripletHelper {
 public:
  static Index GetNumberEntries(const Matrix& matrix);
  static void FillRowCol(Index n_entries, const Matrix& matrix, Index* iRow, Index* jCol,
                         Index row_offset = 0, Index col_offset = 0);
  static void FillValues(Index n_entries, const Matrix& matrix, Number* values);
  static void FillValuesFromVector(Index dim, const Vector& vector, Number* values);
  static void PutValuesInVector(Index dim, const double* values, Vector& vector);
};

}  // namespace Ipopt

#endif  // TELEOPSIM_IPOPT_CUSTOM_KKT
