#include <cmath>
#include <cstdio>
#include <limits>
#include <string>

#include "bindings.hpp"
#include "mog/io/grasp_json.hpp"
#include "mog/io/parse_text.hpp"
#include "mog/io/scene_json.hpp"
#include "mog/grasp/ranking.hpp"
#include "mog/model/observation.hpp"
#include "mog/model/pose_noise.hpp"
#include "mog/model/input_error.hpp"

namespace mog::python {

namespace {

std::string where(const std::string& path) { return path.empty() ? "(document)" : path; }

std::string type_name(py::handle v) { return py::str(py::type::handle_of(v).attr("__name__")).cast<std::string>(); }

std::string utf8(py::handle s, const std::string& source, const std::string& path) {
  Py_ssize_t size = 0;
  const char* data = PyUnicode_AsUTF8AndSize(s.ptr(), &size);
  if (data == nullptr) {  // lone surrogates
    PyErr_Clear();
    throw InputError(source, where(path), "is not valid Unicode text");
  }
  return {data, static_cast<std::size_t>(size)};
}

io::Json convert(py::handle v, const std::string& source, const std::string& path, std::size_t depth) {
  if (v.is_none()) return nullptr;
  if (PyBool_Check(v.ptr())) return v.cast<bool>();
  if (PyLong_Check(v.ptr())) {
    int overflow = 0;
    const long long i = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
    if (overflow == 0) return static_cast<std::int64_t>(i);
    return PyLong_AsDouble(v.ptr());  // beyond int64: a number all the same (inf if huge)
  }
  if (PyFloat_Check(v.ptr())) {
    const double d = PyFloat_AsDouble(v.ptr());
    if (!std::isfinite(d)) {
      throw InputError(source, where(path), "must be a finite number, got " + py::repr(v).cast<std::string>());
    }
    return d;
  }
  if (PyUnicode_Check(v.ptr())) return utf8(v, source, path);
  const bool container = PyDict_Check(v.ptr()) || PyList_Check(v.ptr()) || PyTuple_Check(v.ptr());
  if (container && depth >= io::kMaxJsonDepth) {
    throw InputError(source, {}, "nesting deeper than " + std::to_string(io::kMaxJsonDepth) + " levels at " + where(path));
  }
  if (PyDict_Check(v.ptr())) {
    io::Json obj = io::Json::object();
    for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(v)) {
      if (!PyUnicode_Check(key.ptr())) {
        throw InputError(source, where(path),
                         "keys must be strings, got " + type_name(key) + " " + py::repr(key).cast<std::string>());
      }
      const std::string k = utf8(key, source, path);
      obj[k] = convert(value, source, io::path_key(path, k), depth + 1);
    }
    return obj;
  }
  if (PyList_Check(v.ptr()) || PyTuple_Check(v.ptr())) {
    io::Json arr = io::Json::array();
    std::size_t i = 0;
    for (const py::handle item : v) {
      arr.push_back(convert(item, source, io::path_index(path, i), depth + 1));
      ++i;
    }
    return arr;
  }
  // numpy arrays and scalars: as the lists and numbers they hold.
  const py::module_ numpy = py::module_::import("numpy");
  if (py::isinstance(v, numpy.attr("ndarray")) || py::isinstance(v, numpy.attr("generic"))) {
    return convert(v.attr("tolist")(), source, path, depth);
  }
  throw InputError(source, where(path),
                   "a " + type_name(v) + " cannot be written as JSON (use dicts, lists, strings, numbers, "
                   "booleans and None)");
}

}  // namespace

io::Json to_json(py::handle value, const std::string& source, const std::string& path) {
  return convert(value, source, path, 0);
}

py::object to_python(const io::Json& j) {
  switch (j.type()) {
    case io::Json::value_t::null: return py::none();
    case io::Json::value_t::boolean: return py::bool_(j.get<bool>());
    case io::Json::value_t::number_integer: return py::int_(j.get<std::int64_t>());
    case io::Json::value_t::number_unsigned: return py::int_(j.get<std::uint64_t>());
    case io::Json::value_t::number_float: return py::float_(j.get<double>());
    case io::Json::value_t::string: return py::str(j.get_ref<const std::string&>());
    case io::Json::value_t::array: {
      py::list list;
      for (const io::Json& item : j) list.append(to_python(item));
      return list;
    }
    case io::Json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = to_python(value);
      return dict;
    }
    case io::Json::value_t::binary:
    case io::Json::value_t::discarded: break;
  }
  return py::none();
}

std::vector<std::size_t> group_arg(const model::Scene& scene, const py::object& group) {
  if (group.is_none()) return io::resolve_group(scene, {}, "group");
  if (PyUnicode_Check(group.ptr())) {
    return io::resolve_group(scene, io::parse_id_list(group.cast<std::string>(), "group"), "group");
  }
  std::vector<std::string> list;
  if (!PySequence_Check(group.ptr())) {
    throw InputError("group", {}, "expected None, \"a,b\" or a sequence of object ids, got a " + type_name(group));
  }
  for (const py::handle id : group) {
    if (!PyUnicode_Check(id.ptr())) {
      throw InputError("group", {}, "object ids are strings, got " + type_name(id) + " " + py::repr(id).cast<std::string>());
    }
    list.push_back(id.cast<std::string>());
  }
  if (list.empty()) throw InputError("group", {}, "is empty; give None to grasp every object");
  return io::resolve_group(scene, list, "group");
}

grasp::Grasp grasp_arg(const py::handle& g) {
  if (PyUnicode_Check(g.ptr()) || !PySequence_Check(g.ptr())) {
    throw InputError("grasp", {}, "expected (x, y, theta) in metres, metres, radians, got a " + type_name(g));
  }
  const py::sequence seq = py::reinterpret_borrow<py::sequence>(g);
  std::string text;  // the CLI's --grasp text, so the checks and messages are its own
  for (std::size_t i = 0; i < seq.size(); ++i) {
    const py::handle v = seq[i];
    const bool number = PyFloat_Check(v.ptr()) || PyLong_Check(v.ptr()) ||
                        py::isinstance(v, py::module_::import("numpy").attr("number"));
    if (PyBool_Check(v.ptr()) || !number) {
      throw InputError("grasp", {}, "expected numbers (x, y, theta), got " + py::repr(g).cast<std::string>());
    }
    char buf[40];
    const double d = PyFloat_AsDouble(v.ptr());
    if (PyErr_Occurred() != nullptr) throw py::error_already_set();
    std::snprintf(buf, sizeof buf, "%.17g", d);
    if (i > 0) text += ',';
    text += buf;
  }
  return io::parse_grasp(text, "grasp");
}

std::vector<double> numbers_arg(const py::handle& value, const char* arg, const std::vector<std::string>& names,
                                const std::string& units, bool finite) {
  std::string tuple;
  for (const std::string& n : names) tuple += (tuple.empty() ? "(" : ", ") + n;
  tuple += ")";
  const std::string got = py::repr(value).cast<std::string>();
  if (PyUnicode_Check(value.ptr()) || !PySequence_Check(value.ptr()) || py::len(value) != names.size()) {
    throw InputError(arg, {}, "expected " + tuple + " in " + units + ", got " + got);
  }
  const py::sequence s = py::reinterpret_borrow<py::sequence>(value);
  std::vector<double> v(names.size());
  for (std::size_t k = 0; k < v.size(); ++k) {
    const py::object item = s[k];
    v[k] = PyFloat_AsDouble(item.ptr());
    if (PyBool_Check(item.ptr()) || PyErr_Occurred() != nullptr) {
      PyErr_Clear();
      throw InputError(arg, {}, "expected numbers " + tuple + ", got " + got);
    }
    if (finite && !std::isfinite(v[k])) throw InputError(arg, {}, "must be finite numbers " + tuple + ", got " + got);
  }
  return v;
}

physics::SuccessCriterion criterion_arg(const std::string& criterion) {
  const auto c = physics::parse_criterion(criterion);
  if (!c) throw InputError("criterion", {}, "unknown criterion \"" + criterion + "\" (known: " + physics::criterion_names() + ")");
  return *c;
}

std::uint64_t seed_arg(const py::handle& seed) {
  if (PyBool_Check(seed.ptr()) || !PyLong_Check(seed.ptr())) {
    throw InputError("seed", {}, "expected a non-negative integer below 2^64, got " + py::repr(seed).cast<std::string>());
  }
  return io::parse_uint(py::str(seed).cast<std::string>(), "seed");
}

grasp::CandidateOptions candidate_options_arg(std::int64_t positions, std::int64_t orientations,
                                              const std::string& scheme, const py::handle& seed, bool object_orientations) {
  grasp::CandidateOptions o;
  if (scheme != "grid" && scheme != "random") {
    throw InputError("scheme", {}, "unknown scheme \"" + scheme + "\" (known: grid, random)");
  }
  o.scheme = scheme == "random" ? grasp::PositionScheme::random : grasp::PositionScheme::grid;
  if (positions < 1 || positions > static_cast<std::int64_t>(grasp::kMaxPositions)) {
    throw InputError("positions", {},
                     "must be in [1, " + std::to_string(grasp::kMaxPositions) + "], got " + std::to_string(positions));
  }
  if (orientations < 1 || orientations > static_cast<std::int64_t>(grasp::kMaxOrientations)) {
    throw InputError("orientations", {},
                     "must be in [1, " + std::to_string(grasp::kMaxOrientations) + "], got " +
                         std::to_string(orientations));
  }
  o.num_positions = static_cast<std::size_t>(positions);
  o.num_orientations = static_cast<std::size_t>(orientations);
  o.object_orientations = object_orientations;
  o.seed = seed_arg(seed);
  return o;
}

grasp::Ranking ranking_arg(const std::string& ranking) {
  const std::optional<grasp::Ranking> r = grasp::parse_ranking(ranking);
  if (!r) throw InputError("ranking", {}, "unknown ranking \"" + ranking + "\" (known: predicted, area)");
  return *r;
}

std::optional<model::PoseSigma> pose_sigma_arg(const py::object& sigma) {
  if (sigma.is_none()) return std::nullopt;
  const std::vector<double> v = numbers_arg(sigma, "pose_sigma", {"sxy", "stheta"}, "metres, radians", true);
  const model::PoseSigma s{v[0], v[1]};
  model::validate_pose_sigma(s, "pose_sigma");
  return s;
}

model::Scene observed_scene(const io::Json& doc, const std::string& source, const model::ObjectLibrary& library,
                            const ObservationArgs& args) {
  if (args.strict) {
    if (args.overlap_tolerance) {
      throw InputError("overlap_tolerance", {}, "cannot be combined with strict=True (which allows no overlap)");
    }
    return io::scene_from_json(doc, source, library);
  }
  model::ObservationOptions options;
  if (args.overlap_tolerance) {
    const double t = *args.overlap_tolerance;
    if (!(t >= 0.0 && t <= model::kMaxOverlapTolerance)) {
      throw InputError("overlap_tolerance", {},
                       "must be a length in [0, " + format_number(model::kMaxOverlapTolerance) + "] m, got " +
                           format_number(t));
    }
    options.overlap_tolerance_m = t;
    options.object_sigmas = false;  // the tolerance given holds for every pair
  } else if (const auto sigma = pose_sigma_arg(args.pose_sigma)) {
    options.overlap_tolerance_m = model::overlap_tolerance_for(*sigma);
    options.pose_sigma = *sigma;
  }
  model::ResolvedObservation r = io::observation_from_json(doc, source, library, options);
  for (const model::PoseAdjustment& a : r.adjustments) {
    char mm[32];
    std::snprintf(mm, sizeof mm, "%.3f mm", 1e3 * a.distance_m);
    const std::string message =
        source + ": moved object \"" + r.scene.object(a.index).id() + "\" by " + mm + " to separate overlapping objects";
    if (PyErr_WarnEx(PyExc_UserWarning, message.c_str(), 1) != 0) throw py::error_already_set();
  }
  return std::move(r.scene);
}

py::tuple grasp_tuple(const grasp::Grasp& g) { return py::make_tuple(g.x, g.y, g.theta); }

py::list ids(const model::Scene& scene, const std::vector<std::size_t>& indices) {
  py::list list;
  for (const std::size_t i : indices) list.append(scene.object(i).id());
  return list;
}

}  // namespace mog::python
