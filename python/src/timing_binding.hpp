#pragma once
// The time-optimal planner (include/pardyn/timing, docs/timing.md) bound once for every family:
// robot._c.time_optimal(path, space, limits, options, dyn) -> a TimeOptimalPlan (the planner
// kept alive for sampling). pardyn/timing.py gives it its contract (names, checks, plot).
// The adapter F provides with_timing(o, body): body(Traits{}, Task{}, traits_options).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "family.hpp"
#include "pardyn/timing.hpp"

namespace pardyn_py {

constexpr int kTimingMaxGrid = 4000;     // grid intervals a Python call may ask for
constexpr int kTimingMaxSamples = 4096;  // path points

// What Python keeps of one plan: the grid, and a sampler over the planner.
struct TimeOptimalPlan {
  double duration = 0;
  py::array_t<double> s, sd, t;
  std::function<py::dict(double)> sample;     // every field at a control period dt
  std::function<double(int)> worst_violation;  // max relative excess of any limit, `per` samples an interval
};

inline void register_timing_plan(py::module_& m) {
  py::class_<TimeOptimalPlan>(m, "TimeOptimalPlan", "A time-optimal plan (use pardyn.timing.time_optimal).")
      .def_readonly("duration", &TimeOptimalPlan::duration)
      .def_readonly("s", &TimeOptimalPlan::s)
      .def_readonly("sd", &TimeOptimalPlan::sd)
      .def_readonly("t", &TimeOptimalPlan::t)
      .def("sample", [](const TimeOptimalPlan& p, double dt) { return p.sample(dt); }, py::arg("dt"))
      .def("worst_violation", [](const TimeOptimalPlan& p, int per) { return p.worst_violation(per); },
           py::arg("per_interval") = 32);
}

// A planner sized for kTimingMaxGrid is some 5 MB, and its construction (zeroing the grid's
// points) cost about half of a 200-interval Delta plan when every call built a new one. Plans
// keep their planner alive for sampling, so the planners are recycled: a finished plan's
// planner returns here and the next call reuses it (at most kPoolSize kept). The pool is
// leaked on purpose, so that no plan destroyed late in interpreter shutdown outlives it.
template <class T>
std::shared_ptr<T> pooled() {
  constexpr std::size_t kPoolSize = 4;
  struct Pool {
    std::mutex mutex;
    std::vector<T*> free;
  };
  static Pool* pool = new Pool;
  T* object = nullptr;
  {
    std::lock_guard<std::mutex> lock(pool->mutex);
    if (!pool->free.empty()) {
      object = pool->free.back();
      pool->free.pop_back();
    }
  }
  if (object == nullptr) object = new T();
  return std::shared_ptr<T>(object, [](T* done) {
    std::lock_guard<std::mutex> lock(pool->mutex);
    if (pool->free.size() < kPoolSize) pool->free.push_back(done);
    else delete done;
  });
}

template <int N>
Eigen::Matrix<double, N, 1> vec_n(const py::dict& d, const char* key, double fallback) {
  Eigen::Matrix<double, N, 1> v = Eigen::Matrix<double, N, 1>::Constant(fallback);
  if (!d.contains(key) || d[key].is_none()) return v;
  const auto a = numbers("time_optimal", key, d[key]);
  if (a.ndim() != 1 || a.shape(0) != N)
    throw py::value_error(std::string("time_optimal: ") + key + " must have " + std::to_string(N) + " values");
  for (int i = 0; i < N; ++i) v(i) = a.at(i);
  return v;
}

template <class Planner, class Path>
TimeOptimalPlan keep(std::shared_ptr<Planner> planner, std::shared_ptr<Path> path) {
  TimeOptimalPlan out;
  const int n = planner->grid();
  out.duration = planner->duration();
  out.s = py::array_t<double>(n + 1);
  out.sd = py::array_t<double>(n + 1);
  out.t = py::array_t<double>(n + 1);
  for (int i = 0; i <= n; ++i) {
    out.s.mutable_at(i) = planner->s(i);
    out.sd.mutable_at(i) = planner->sd(i);
    out.t.mutable_at(i) = planner->time(i);
  }
  out.sample = [planner, path](double dt) {
    const int count = planner->sample_count(dt);
    constexpr int N = Planner::N;
    py::array_t<double> t(count), s(count), sd(count), sdd(count);
    py::array_t<double> p({count, 3}), pd({count, 3}), pdd({count, 3});
    py::array_t<double> th({count, N}), thd({count, N}), thdd({count, N}), tau({count, N}), volt({count, N});
    typename Planner::Sample x;
    for (int k = 0; k < count; ++k) {
      const double tk = std::min(k * dt, planner->duration());
      const pardyn::timing::Status st = planner->sample(tk, x);
      if (st != pardyn::timing::Status::Ok)
        throw py::value_error(std::string("time_optimal: sample: ") + pardyn::timing::to_string(st));
      t.mutable_at(k) = x.t; s.mutable_at(k) = x.s; sd.mutable_at(k) = x.sd; sdd.mutable_at(k) = x.sdd;
      for (int j = 0; j < 3; ++j) {
        p.mutable_at(k, j) = x.p(j); pd.mutable_at(k, j) = x.pd(j); pdd.mutable_at(k, j) = x.pdd(j);
      }
      for (int j = 0; j < N; ++j) {
        th.mutable_at(k, j) = x.theta(j); thd.mutable_at(k, j) = x.thetad(j); thdd.mutable_at(k, j) = x.thetadd(j);
        tau.mutable_at(k, j) = x.tau(j); volt.mutable_at(k, j) = x.voltage(j);
      }
    }
    using namespace pybind11::literals;
    return py::dict("t"_a = t, "s"_a = s, "sd"_a = sd, "sdd"_a = sdd, "p"_a = p, "pd"_a = pd, "pdd"_a = pdd,
                    "theta"_a = th, "thetad"_a = thd, "thetadd"_a = thdd, "tau"_a = tau, "voltage"_a = volt);
  };
  out.worst_violation = [planner](int per) { return planner->worst_violation(per); };
  (void)path;
  return out;
}

// One plan in double: path (M, 3) points in task ("task") or joint ("joint") coordinates.
template <class F, class Cls>
void bind_timing(Cls& c) {
  using R = Robot<F>;
  c.def("time_optimal", [](const R& r, py::object path_obj, const std::string& space, py::dict lim, py::dict opt,
                           py::dict dyn_opts) {
    namespace tm = pardyn::timing;
    const auto& m = r.md;
    const auto o = F::template options<double>("time_optimal", dyn_opts);
    const auto pts = numbers("time_optimal", "path", path_obj);
    if (pts.ndim() != 2 || pts.shape(1) != 3)
      throw py::value_error("time_optimal: path must have shape (M, 3), got " + shape_string(pts));
    const int count = static_cast<int>(pts.shape(0));
    if (count > kTimingMaxSamples)
      throw py::value_error("time_optimal: path has " + std::to_string(count) + " points, at most " +
                            std::to_string(kTimingMaxSamples));
    return F::with_timing(o, [&](auto traits, auto task, auto topt) -> py::object {
      using T = decltype(traits);
      using Task = decltype(task);
      using Planner = tm::TimeOptimal<T, kTimingMaxGrid, 3>;
      using Path = tm::CubicPath<double, 3, kTimingMaxSamples>;
      auto path = pooled<Path>();
      tm::Status st = path->fit(pts.data(), count);
      if (st != tm::Status::Ok) throw py::value_error(std::string("time_optimal: path: ") + tm::to_string(st));
      tm::Limits<double, 3, 3> L;
      L.tau_hi = vec_n<3>(lim, "tau_hi", std::numeric_limits<double>::infinity());
      L.tau_lo = vec_n<3>(lim, "tau_lo", -std::numeric_limits<double>::infinity());
      L.thetad_max = vec_n<3>(lim, "thetad_max", std::numeric_limits<double>::infinity());
      L.pd_max = vec_n<3>(lim, "pd_max", std::numeric_limits<double>::infinity());
      L.pdd_max = vec_n<3>(lim, "pdd_max", std::numeric_limits<double>::infinity());
      if (lim.contains("motor") && !lim["motor"].is_none()) {
        const py::dict mo = lim["motor"];
        L.use_motors = true;
        for (int i = 0; i < 3; ++i) {
          auto& d = L.motor[i];
          d.R = number("time_optimal", "motor.R", mo["R"]);
          d.L = number("time_optimal", "motor.L", mo["L"]);
          d.Kt = number("time_optimal", "motor.Kt", mo["Kt"]);
          d.J = number("time_optimal", "motor.J", mo["J"]);
          d.b = number("time_optimal", "motor.b", mo["b"]);
          d.gear = number("time_optimal", "motor.gear", mo["gear"]);
          d.v_supply = number("time_optimal", "motor.v_supply", mo["v_supply"]);
        }
      }
      if (!L.valid()) throw py::value_error("time_optimal: invalid limits (tau_lo <= tau_hi, positive speeds, motor)");
      tm::Options<double> O;
      O.grid = opt["grid"].cast<int>();
      O.start_speed = opt["start_speed"].cast<double>();
      O.end_speed = opt["end_speed"].cast<double>();
      const char* speed_names[2] = {"start_speed", "end_speed"};
      const double speeds[2] = {O.start_speed, O.end_speed};
      for (int k = 0; k < 2; ++k)  // the kernel refuses them (InvalidParameters); say which
        if (speeds[k] > O.sd_max)
          throw py::value_error(std::string("time_optimal: ") + speed_names[k] +
                                " must be at most the planner's path-speed cap " + std::to_string(O.sd_max) +
                                ", got " + std::to_string(speeds[k]));
      if (!(O.grid >= 2 && O.grid <= kTimingMaxGrid))
        throw py::value_error("time_optimal: grid must be in [2, " + std::to_string(kTimingMaxGrid) + "], got " +
                              std::to_string(O.grid));
      auto planner = pooled<Planner>();
      tm::Report<double> rep;
      {
        py::gil_scoped_release release;
        rep = space == "joint" ? planner->plan_joint(m, *path, L, O, topt)
                               : planner->template plan_task<Task>(m, *path, L, O, topt);
      }
      if (rep.status != tm::Status::Ok) {
        std::string where;
        if (rep.index >= 0) where += " at grid point " + std::to_string(rep.index) + " (s = " + show(rep.s) + ")";
        if (rep.actuator >= 0) where += ", actuator " + std::to_string(rep.actuator);
        if (rep.limit != tm::Limit::None) where += std::string(", limit: ") + tm::to_string(rep.limit);
        throw py::value_error(std::string("time_optimal: ") + tm::to_string(rep.status) + where);
      }
      return py::cast(keep(planner, path));
    });
  }, py::arg("path"), py::arg("space"), py::arg("limits"), py::arg("options"), py::arg("dynamics") = py::dict());
}

}  // namespace pardyn_py
