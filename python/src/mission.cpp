// _Mission: a mission loaded and validated by the CLI library (load_mission / parse_mission), its analyses run
// through the CLI's registry (run_analyses, results_json), so a Python result is the JSON `dtes <command> --json`
// prints, number for number. The GIL is released while an analysis runs (other Python threads keep going).
#include <pybind11/numpy.h>
#include <pybind11/stl.h>
#include <pybind11_json/pybind11_json.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fmt/format.h>

#include "bindings.hpp"
#include "interrupt.hpp"
#include "dtes/cli/registry.hpp"
#include "dtes/error.hpp"
#include "dtes/json_reader.hpp"
#include "dtes/mission_common.hpp"

namespace py = pybind11;

namespace dtes::python {
namespace {

std::vector<cli::Analysis> analyses_from_names(const cli::Mission& m, const std::vector<std::string>& names) {
  if (names.empty()) return cli::available_analyses(m);  // like `dtes report`: every section present
  std::vector<cli::Analysis> out;
  for (const auto& n : names) {
    const auto a = cli::analysis_from_name(n);
    if (!a) throw InputError(fmt::format("run: unknown analysis \"{}\" (expected {})", n, cli::analysis_names()));
    out.push_back(*a);
  }
  return out;
}

// One NumPy array per Sample field, named as in `dtes deploy --csv` (units in the name).
py::dict series_arrays(const deployment::Result& r) {
  using Field = double deployment::Sample::*;
  static const std::vector<std::pair<const char*, Field>> fields = {
      {"t_s", &deployment::Sample::t_s},
      {"x1_m", &deployment::Sample::x1_m}, {"y1_m", &deployment::Sample::y1_m}, {"z1_m", &deployment::Sample::z1_m},
      {"x2_m", &deployment::Sample::x2_m}, {"y2_m", &deployment::Sample::y2_m}, {"z2_m", &deployment::Sample::z2_m},
      {"vx1_m_s", &deployment::Sample::vx1_m_s}, {"vy1_m_s", &deployment::Sample::vy1_m_s},
      {"vz1_m_s", &deployment::Sample::vz1_m_s}, {"vx2_m_s", &deployment::Sample::vx2_m_s},
      {"vy2_m_s", &deployment::Sample::vy2_m_s}, {"vz2_m_s", &deployment::Sample::vz2_m_s},
      {"free_length_m", &deployment::Sample::free_length_m}, {"length_m", &deployment::Sample::length_m},
      {"tension_N", &deployment::Sample::tension_N}, {"theta_rad", &deployment::Sample::theta_rad},
      {"phi_rad", &deployment::Sample::phi_rad}, {"damper_extension_m", &deployment::Sample::damper_extension_m}};
  py::dict out;
  const auto n = static_cast<py::ssize_t>(r.samples.size());
  for (const auto& [name, field] : fields) {
    py::array_t<double> a(n);
    auto w = a.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < n; ++i) w(i) = r.samples[static_cast<std::size_t>(i)].*field;
    out[name] = std::move(a);
  }
  return out;
}

// The directory a mission file's tables are relative to, absolute: a mission kept while the program changes its
// working directory (os.chdir) must still read its own tables, not whatever file of that name the new one holds.
std::string absolute_dir(const std::string& dir) {
  const std::filesystem::path d = dir.empty() ? std::filesystem::current_path() : std::filesystem::absolute(dir);
  return d.lexically_normal().string();
}

// cli::load_mission with the mission's directory made absolute (the same reader, overrides and blame).
std::shared_ptr<PyMission> loaded(const std::string& file, const std::vector<std::string>& overrides) {
  nlohmann::json doc = read_mission_document(file);
  for (const auto& o : overrides) apply_override(doc, o);
  auto pm = std::make_shared<PyMission>();
  try {
    const std::string dir = absolute_dir(std::filesystem::path(file).parent_path().string());
    pm->mission = cli::parse_mission(std::move(doc), file, dir);
  } catch (const InputError& e) {
    throw cli::blame_overrides(e, file, overrides);
  }
  pm->overrides = overrides;
  return pm;
}

std::shared_ptr<PyMission> parsed(const py::object& document, const std::string& source, const std::string& dir,
                                  const std::vector<std::string>& overrides) {
  nlohmann::json doc = to_checked_json(document, source);
  try {
    for (const auto& o : overrides) apply_override(doc, o);
  } catch (const InputError& e) {
    throw e.in_source(source);
  }
  auto pm = std::make_shared<PyMission>();
  try {
    pm->mission = cli::parse_mission(std::move(doc), source, absolute_dir(dir));
  } catch (const InputError& e) {
    throw cli::blame_overrides(e, source, overrides);  // a bad value of `set` is that set's, as for load()
  }
  pm->overrides = overrides;
  return pm;
}

// The analyses run, an error about the mission blamed as at load: a section a `set` removed
// (set={"/lifetime": None}, then run("lifetime")) is missing by that set, not by the file, which has it.
cli::Results run_blamed(const PyMission& pm, const std::vector<cli::Analysis>& which) {
  try {
    return run_interruptible([&] { return cli::run_analyses(pm.mission, which); });
  } catch (const InputError& e) {
    throw cli::blame_overrides(e, pm.mission.source, pm.overrides);
  }
}

}  // namespace

namespace {
// One Python value as JSON, refused (InputError naming its JSON path) rather than converted silently or recursed
// without end: deeper than kMaxJsonDepth (a self-referential dict or list is infinitely deep), bytes (pybind11_json
// would write them as base64), a key that is not a string, a float that is not finite, any other type.
nlohmann::json checked(const py::handle& v, const std::string& path, std::size_t depth, const std::string& source) {
  auto refuse = [&](const std::string& what) { throw InputError(source, path.empty() ? "/" : path, what); };
  if (depth > kMaxJsonDepth)
    refuse(fmt::format("nested deeper than {} dicts/lists (a self-referential dict or list?)", kMaxJsonDepth));
  if (v.is_none()) return nullptr;
  // A NumPy value as the Python value its tolist() gives: np.bool_ has __index__ and would pass as the integer 1
  // (where True is a bool), and an array (0-d or not) is neither a list nor a number. Depth still counts, so an
  // object array that holds itself ends at the limit.
  const py::object module = py::type::of(v).attr("__module__");
  if (py::isinstance<py::str>(module) && module.cast<std::string>().rfind("numpy", 0) == 0 && py::hasattr(v, "tolist"))
    return checked(v.attr("tolist")(), path, depth + 1, source);
  if (py::isinstance<py::bool_>(v)) return v.cast<bool>();
  if (py::isinstance<py::bytes>(v) || py::isinstance<py::bytearray>(v) || PyMemoryView_Check(v.ptr()))
    refuse("expected a JSON value (str, number, bool, None, list, dict), got bytes");
  if (py::isinstance<py::str>(v)) return v.cast<std::string>();
  if (py::isinstance<py::int_>(v) || py::hasattr(v, "__index__")) {
    const py::int_ i = py::reinterpret_steal<py::int_>(PyNumber_Index(v.ptr()));
    if (!i) throw py::error_already_set();
    int overflow = 0;
    const long long x = PyLong_AsLongLongAndOverflow(i.ptr(), &overflow);
    if (overflow != 0)
      refuse(fmt::format("the integer {} is outside the 64-bit range", py::repr(i).cast<std::string>()));
    return x;
  }
  if (py::isinstance<py::float_>(v) || py::hasattr(v, "__float__")) {
    const double x = v.cast<double>();
    if (!std::isfinite(x)) refuse(fmt::format("expected a finite number, got {}", x));
    return x;
  }
  if (py::isinstance<py::dict>(v)) {
    nlohmann::json out = nlohmann::json::object();
    for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(v)) {
      if (!py::isinstance<py::str>(key))
        refuse(fmt::format("a key that is not a str ({})", py::repr(key).cast<std::string>()));
      const std::string k = key.cast<std::string>();
      if (k.find('\0') != std::string::npos) refuse("a NUL character in a key");
      std::string token;
      for (char c : k) token += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
      out[k] = checked(value, path + "/" + token, depth + 1, source);
    }
    return out;
  }
  if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
    nlohmann::json out = nlohmann::json::array();
    std::size_t i = 0;
    for (const auto& e : py::reinterpret_borrow<py::sequence>(v))
      out.push_back(checked(e, fmt::format("{}/{}", path, i++), depth + 1, source));
    return out;
  }
  refuse(fmt::format("expected a JSON value (str, number, bool, None, list, dict), got {}",
                     py::str(py::type::of(v).attr("__name__")).cast<std::string>()));
  return nullptr;
}
}  // namespace

nlohmann::json to_checked_json(const py::handle& value, const std::string& source) {
  return checked(value, "", 1, source);
}

void bind_mission(py::module_& m) {
  // A value of `set` as the JSON text of a --set (checked as a mission dict is).
  m.def("_json_text", [](const py::object& value, const std::string& where) {
    return to_checked_json(value, where).dump();
  });
  py::class_<PyMission, std::shared_ptr<PyMission>>(m, "_Mission")
      .def_static("load", &loaded, py::arg("file"), py::arg("overrides"))
      .def_static("from_json", &parsed, py::arg("document"), py::arg("source"), py::arg("mission_dir"),
                  py::arg("overrides"))
      .def_property_readonly("document", [](const PyMission& pm) { return pm.mission.document; })
      .def_property_readonly("source", [](const PyMission& pm) { return file_name_text(pm.mission.source); })
      .def_property_readonly("mission_dir",
                             [](const PyMission& pm) { return file_name_text(pm.mission.common.mission_dir); })
      .def_property_readonly("name", [](const PyMission& pm) { return message_text(pm.mission.common.name); })
      .def_property_readonly("analyses",
                             [](const PyMission& pm) {
                               std::vector<std::string> names;
                               for (auto a : cli::available_analyses(pm.mission)) names.push_back(cli::name_of(a));
                               return names;
                             })
      .def("run",
           [](PyMission& pm, const std::vector<std::string>& names) {
             const auto which = analyses_from_names(pm.mission, names);
             return cli::results_json(pm.mission, run_blamed(pm, which));
           },
           py::arg("analyses"))
      .def("deployment_series",
           [](PyMission& pm) {
             return series_arrays(*run_blamed(pm, {cli::Analysis::deployment}).deployment);
           })
      // The benchmark's reference: the same C++ call `dtes deploy --json` makes (run_analyses + results_json),
      // timed in C++ with no Python in the loop; seconds per call, one entry per repeat.
      .def("_time_cpp_deployment", [](PyMission& pm, int repeats) {
        std::vector<double> seconds;
        py::gil_scoped_release nogil;
        for (int i = 0; i < repeats; ++i) {
          const auto t0 = std::chrono::steady_clock::now();
          const auto j = cli::results_json(pm.mission, cli::run_analyses(pm.mission, {cli::Analysis::deployment}));
          const auto t1 = std::chrono::steady_clock::now();
          if (j.empty()) throw std::logic_error("no result");
          seconds.push_back(std::chrono::duration<double>(t1 - t0).count());
        }
        return seconds;
      });
}

}  // namespace dtes::python
