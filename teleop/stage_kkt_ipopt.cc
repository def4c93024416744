// The only file that includes teleop/ipopt_abi.h: reads Ipopt's augmented systems into the
// plain triplets of teleop/stage_kkt_map.h and answers Ipopt's AugSystemSolver interface.
#include "teleop/stage_kkt_ipopt.h"

#include <algorithm>
#include <cmath>
#include <coin/IpIpoptApplication.hpp>
#include <string>
#include <utility>

#include "teleop/ipopt_abi.h"

namespace teleopsim::teleop {

#if TELEOPSIM_IPOPT_CUSTOM_KKT

namespace {

using Ipopt::ESymSolverStatus;
using Ipopt::Index;
using Ipopt::Number;

class StageKktAugSolver final : public Ipopt::AugSystemSolver {
 public:
  StageKktAugSolver(StageLayout layout, KktSolverStats* stats) : layout_(std::move(layout)), stats_(stats) {}

  bool InitializeImpl(const Ipopt::OptionsList&, const std::string&) override {
    have_factor_ = false;
    // libipopt's inline Initialize() stored the journalist before calling us: a null one
    // would mean that ipopt_abi.h's layout does not match the library.
    return JournalistOrNull() != nullptr;
  }

  // A function-try-block: no exception may cross into Ipopt.
  ESymSolverStatus Solve(const Ipopt::SymMatrix* W, Number W_factor, const Ipopt::Vector* D_x, Number delta_x,
                         const Ipopt::Vector* D_s, Number delta_s, const Ipopt::Matrix* J_c,
                         const Ipopt::Vector* D_c, Number delta_c, const Ipopt::Matrix* J_d,
                         const Ipopt::Vector* D_d, Number delta_d, const Ipopt::Vector& rhs_x,
                         const Ipopt::Vector& rhs_s, const Ipopt::Vector& rhs_c, const Ipopt::Vector& rhs_d,
                         Ipopt::Vector& sol_x, Ipopt::Vector& sol_s, Ipopt::Vector& sol_c,
                         Ipopt::Vector& sol_d, bool check_NegEVals, Index numberOfNegEVals) override try {
    if (J_c == nullptr || J_d == nullptr) return Ipopt::SYMSOLVER_FATAL_ERROR;
    const int n_x = rhs_x.Dim(), n_c = rhs_c.Dim(), n_d = rhs_d.Dim();
    if (rhs_s.Dim() != n_d) return Ipopt::SYMSOLVER_FATAL_ERROR;
    const Index nnz_w = W ? Ipopt::TripletHelper::GetNumberEntries(*W) : 0;
    if (!analysed_ || n_x != pattern_.n_x || n_c != pattern_.n_c || n_d != pattern_.n_d ||
        nnz_w != static_cast<Index>(pattern_.w_row.size()) ||
        Ipopt::TripletHelper::GetNumberEntries(*J_c) != static_cast<Index>(pattern_.c_row.size()) ||
        Ipopt::TripletHelper::GetNumberEntries(*J_d) != static_cast<Index>(pattern_.d_row.size())) {
      Analyse(W, *J_c, *J_d, n_x, n_c, n_d);
      analysed_ = true;
      have_factor_ = false;
      if (stats_) stats_->structure_ok = map_.structured();
    }
    Key key{TagOf(W), TagOf(J_c), TagOf(J_d), TagOf(D_x), TagOf(D_s), TagOf(D_c), TagOf(D_d),
            W,        J_c,        J_d,        D_x,        D_s,        D_c,        D_d,
            W_factor, delta_x,    delta_s,    delta_c,    delta_d};
    if (!have_factor_ || !(key == key_)) {
      have_factor_ = false;
      key_ = key;
      AugSystemValues& v = values_;
      v.w_factor = W_factor;
      // W_factor = 0 means "no Hessian": Ipopt then passes a matrix it never filled (the
      // least-square multipliers pass W = uninitialized_h()), whose values must not be read:
      // 0 x an uninitialised NaN is NaN, and the factorisation would depend on the heap's
      // history (a replay that differed from its drive found it).
      if (W && W_factor != 0.0)
        Ipopt::TripletHelper::FillValues(nnz_w, *W, v.w.data());
      else
        std::fill(v.w.begin(), v.w.end(), 0.0);
      Ipopt::TripletHelper::FillValues(static_cast<Index>(v.c.size()), *J_c, v.c.data());
      Ipopt::TripletHelper::FillValues(static_cast<Index>(v.d.size()), *J_d, v.d.data());
      v.dx.assign(n_x, 0.0);
      v.ds.assign(n_d, 0.0);
      if (D_x) Ipopt::TripletHelper::FillValuesFromVector(n_x, *D_x, v.dx.data());
      if (D_s) Ipopt::TripletHelper::FillValuesFromVector(n_d, *D_s, v.ds.data());
      for (double& x : v.dx) x += delta_x;
      for (double& x : v.ds) x += delta_s;
      // The Riccati path needs exact equality rows (no delta_c, no D_c) and positive
      // slack curvature; Ipopt's main iterations always give that.
      use_riccati_ = map_.structured() && D_c == nullptr && D_d == nullptr && delta_c == 0.0 &&
                     delta_d >= 0.0 && (v.ds.empty() || *std::min_element(v.ds.begin(), v.ds.end()) > 0.0);
      if (use_riccati_) {
        const bool ok = map_.Factor(pattern_, v, delta_d);
        if (stats_) ++stats_->riccati_factorizations;
        if (!ok) {
          if (stats_) ++stats_->riccati_not_positive_definite;
          neg_evals_ = numberOfNegEVals + 1;  // "too many": Ipopt then raises delta_x
          if (check_NegEVals) return Ipopt::SYMSOLVER_WRONG_INERTIA;
          use_riccati_ = false;  // asked without inertia check: solve it the general way
        }
      }
      if (!use_riccati_) {
        std::vector<double> dc(n_c, -delta_c), dd(n_d, -delta_d);
        if (D_c) {
          std::vector<double> x(n_c);
          Ipopt::TripletHelper::FillValuesFromVector(n_c, *D_c, x.data());
          for (int i = 0; i < n_c; ++i) dc[i] += x[i];
        }
        if (D_d) {
          std::vector<double> x(n_d);
          Ipopt::TripletHelper::FillValuesFromVector(n_d, *D_d, x.data());
          for (int i = 0; i < n_d; ++i) dd[i] += x[i];
        }
        if (stats_) ++stats_->general_factorizations;
        if (!ldlt_.Factor(pattern_, v, dc, dd)) return Ipopt::SYMSOLVER_SINGULAR;
        neg_evals_ = ldlt_.negative_eigenvalues();
        if (check_NegEVals && neg_evals_ != numberOfNegEVals) return Ipopt::SYMSOLVER_WRONG_INERTIA;
      } else {
        neg_evals_ = n_c + n_d;  // Riccati succeeded: the inertia is (n_x + n_d, n_c + n_d, 0)
      }
      have_factor_ = true;
    }
    if (check_NegEVals && neg_evals_ != numberOfNegEVals) return Ipopt::SYMSOLVER_WRONG_INERTIA;
    if (stats_) ++stats_->solves;
    rx_.resize(n_x);
    rs_.resize(n_d);
    rc_.resize(n_c);
    rd_.resize(n_d);
    Ipopt::TripletHelper::FillValuesFromVector(n_x, rhs_x, rx_.data());
    Ipopt::TripletHelper::FillValuesFromVector(n_d, rhs_s, rs_.data());
    Ipopt::TripletHelper::FillValuesFromVector(n_c, rhs_c, rc_.data());
    Ipopt::TripletHelper::FillValuesFromVector(n_d, rhs_d, rd_.data());
    sx_.resize(n_x);
    ss_.resize(n_d);
    sc_.resize(n_c);
    sd_.resize(n_d);
    if (use_riccati_) {
      map_.Solve(pattern_, values_, rx_.data(), rs_.data(), rc_.data(), rd_.data(), sx_.data(), ss_.data(),
                 sc_.data(), sd_.data());
    } else {
      ldlt_.Solve(pattern_, rx_.data(), rs_.data(), rc_.data(), rd_.data(), sx_.data(), ss_.data(),
                  sc_.data(), sd_.data());
    }
    for (const std::vector<double>* s : {&sx_, &ss_, &sc_, &sd_})
      for (double x : *s)
        if (!std::isfinite(x)) return Ipopt::SYMSOLVER_SINGULAR;
    Ipopt::TripletHelper::PutValuesInVector(n_x, sx_.data(), sol_x);
    Ipopt::TripletHelper::PutValuesInVector(n_d, ss_.data(), sol_s);
    Ipopt::TripletHelper::PutValuesInVector(n_c, sc_.data(), sol_c);
    Ipopt::TripletHelper::PutValuesInVector(n_d, sd_.data(), sol_d);
    return Ipopt::SYMSOLVER_SUCCESS;
  } catch (...) {
    return Ipopt::SYMSOLVER_FATAL_ERROR;
  }

  Index NumberOfNegEVals() const override { return neg_evals_; }
  bool ProvidesInertia() const override { return true; }
  bool IncreaseQuality() override { return false; }  // direct solves: nothing to tighten

 private:
  // What the current factorisation was computed from: Ipopt changes a matrix's or vector's
  // tag whenever its values change.
  struct Key {
    Ipopt::TaggedObject::Tag w = 0, jc = 0, jd = 0, dx = 0, ds = 0, dc = 0, dd = 0;
    const void* pw = nullptr;
    const void* pjc = nullptr;
    const void* pjd = nullptr;
    const void* pdx = nullptr;
    const void* pds = nullptr;
    const void* pdc = nullptr;
    const void* pdd = nullptr;
    double w_factor = 0, dx_s = 0, ds_s = 0, dc_s = 0, dd_s = 0;
    bool operator==(const Key&) const = default;
  };
  template <class T>
  static Ipopt::TaggedObject::Tag TagOf(const T* p) {
    return p ? p->GetTag() : 0;
  }

  // Reads the triplet structure (Ipopt's triplets are 1-based) once per structure and lets
  // the stage map derive the stage blocks from it.
  void Analyse(const Ipopt::SymMatrix* W, const Ipopt::Matrix& J_c, const Ipopt::Matrix& J_d, int n_x,
               int n_c, int n_d) {
    AugSystemPattern& p = pattern_;
    p.n_x = n_x;
    p.n_c = n_c;
    p.n_d = n_d;
    const Index nnz_w = W ? Ipopt::TripletHelper::GetNumberEntries(*W) : 0;
    const Index nnz_c = Ipopt::TripletHelper::GetNumberEntries(J_c);
    const Index nnz_d = Ipopt::TripletHelper::GetNumberEntries(J_d);
    p.w_row.resize(nnz_w);
    p.w_col.resize(nnz_w);
    p.c_row.resize(nnz_c);
    p.c_col.resize(nnz_c);
    p.d_row.resize(nnz_d);
    p.d_col.resize(nnz_d);
    if (W) Ipopt::TripletHelper::FillRowCol(nnz_w, *W, p.w_row.data(), p.w_col.data());
    Ipopt::TripletHelper::FillRowCol(nnz_c, J_c, p.c_row.data(), p.c_col.data());
    Ipopt::TripletHelper::FillRowCol(nnz_d, J_d, p.d_row.data(), p.d_col.data());
    for (auto* v : {&p.w_row, &p.w_col, &p.c_row, &p.c_col, &p.d_row, &p.d_col})
      for (int& i : *v) --i;
    values_.w.resize(nnz_w);
    values_.c.resize(nnz_c);
    values_.d.resize(nnz_d);
    ldlt_.ForgetPattern();
    map_.Analyse(layout_, p);
  }

  StageLayout layout_;
  KktSolverStats* stats_;
  AugSystemPattern pattern_;
  AugSystemValues values_;
  StageKktMap map_;
  AugSystemLdlt ldlt_;

  bool analysed_ = false;
  bool have_factor_ = false, use_riccati_ = false;
  Key key_;
  Index neg_evals_ = 0;
  std::vector<double> rx_, rs_, rc_, rd_, sx_, ss_, sc_, sd_;
};

static_assert(sizeof(Index) == sizeof(int), "AugSystemPattern holds Ipopt's Index as int");

}  // namespace

struct StageKktPlugin::Impl {
  Ipopt::SmartPtr<Ipopt::AlgorithmBuilder> builder;  // holds the StageKktAugSolver
  bool optimized = false;                            // OptimizeNLP called once
};

bool StageKktPlugin::Available() { return true; }

std::unique_ptr<StageKktPlugin> StageKktPlugin::Create(StageLayout layout, KktSolverStats* stats) {
  auto impl = std::make_unique<Impl>();
  impl->builder = new Ipopt::AlgorithmBuilder(new StageKktAugSolver(std::move(layout), stats));
  return std::unique_ptr<StageKktPlugin>(new StageKktPlugin(std::move(impl)));
}

Ipopt::ApplicationReturnStatus StageKktPlugin::Optimize(Ipopt::IpoptApplication& app,
                                                        const Ipopt::SmartPtr<Ipopt::NLP>& nlp) {
  if (!impl_->optimized) {
    impl_->optimized = true;
    return app.OptimizeNLP(nlp, impl_->builder);
  }
  return app.ReOptimizeNLP(nlp);
}

#else  // !TELEOPSIM_IPOPT_CUSTOM_KKT: Ipopt's internals may differ; MUMPS only

struct StageKktPlugin::Impl {};

bool StageKktPlugin::Available() { return false; }

std::unique_ptr<StageKktPlugin> StageKktPlugin::Create(StageLayout, KktSolverStats*) { return nullptr; }

Ipopt::ApplicationReturnStatus StageKktPlugin::Optimize(Ipopt::IpoptApplication&,
                                                        const Ipopt::SmartPtr<Ipopt::NLP>&) {
  return Ipopt::Internal_Error;  // unreachable: Create() returned nullptr
}

#endif  // TELEOPSIM_IPOPT_CUSTOM_KKT

StageKktPlugin::StageKktPlugin(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
StageKktPlugin::~StageKktPlugin() = default;

}  // namespace teleopsim::teleop
