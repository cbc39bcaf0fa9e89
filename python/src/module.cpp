// sharplines._sharplines: the library on numpy arrays (pybind11). python/sharplines/__init__.py
// wraps it in the module users import; the conversions live here, the conveniences there.
//
// Keyword parameters are generated from param_table.hpp, the list the command line walks:
// each option without its leading "--", dashes as underscores ("--noise-threshold" ->
// noise_threshold), same defaults and ranges, same messages when out of range.
#include "sharplines/detect.hpp"
#include "sharplines/error.hpp"
#include "sharplines/eval.hpp"
#include "sharplines/io.hpp"
#include "sharplines/mesh.hpp"
#include "sharplines/mesh_sample.hpp"
#include "sharplines/param_table.hpp"
#include "sharplines/resources.hpp"
#include "sharplines/scan.hpp"
#include "sharplines/synth.hpp"

#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>

namespace py = pybind11;
namespace sl = sharplines;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

// "--noise-threshold" -> "noise_threshold".
std::string python_name(std::string_view option) {
  std::string name(option.substr(2));
  for (char& c : name)
    if (c == '-') c = '_';
  return name;
}

// An (N, 3) array of any real dtype as a cloud; ValueError naming `what` otherwise.
sl::PointCloud to_cloud(const py::handle& points, const std::string& what) {
  Array a;
  try {
    a = Array::ensure(points);
  } catch (const py::error_already_set&) {
    a = Array();
  }
  if (!a) throw py::value_error(what + ": expected an (N, 3) array of x, y, z coordinates");
  if (a.ndim() != 2 || a.shape(1) != 3) {
    std::string shape = "(";
    for (py::ssize_t d = 0; d < a.ndim(); ++d) shape += (d ? ", " : "") + std::to_string(a.shape(d));
    if (a.ndim() == 1) shape += ",";
    throw py::value_error(what + ": expected an (N, 3) array of x, y, z coordinates, got shape " + shape + ")");
  }
  sl::PointCloud cloud;
  cloud.points.resize(static_cast<std::size_t>(a.shape(0)));
  const auto view = a.unchecked<2>();
  for (py::ssize_t i = 0; i < a.shape(0); ++i) cloud.points[static_cast<std::size_t>(i)] = {view(i, 0), view(i, 1), view(i, 2)};
  return cloud;
}

template <class T>
py::array_t<T> array_of(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  std::copy(v.begin(), v.end(), a.mutable_data());
  return a;
}

template <class V>
py::array rows_of(const std::vector<V>& v) {
  using S = typename V::Scalar;
  py::array_t<S> a({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  S* out = a.mutable_data();
  for (const V& x : v) *out++ = x.x(), *out++ = x.y(), *out++ = x.z();
  return a;
}

py::array bools_of(const std::vector<std::uint8_t>& v, std::size_t n) {
  py::array_t<bool> a(static_cast<py::ssize_t>(n));
  bool* out = a.mutable_data();
  for (std::size_t i = 0; i < n; ++i) out[i] = i < v.size() && v[i] != 0;
  return a;
}

// Curves <-> {"positions", "vertices", "offsets", "kinds", "closed", "spacing"} and, when
// known, "faces", "dihedral", "convexity" (per curve) and "side_normals" (per position).
py::dict curves_to_dict(const sl::Curves& c) {
  std::vector<std::int64_t> vertices, offsets{0};
  std::vector<std::uint8_t> kinds;
  std::vector<std::uint8_t> closed;
  for (const sl::Curve& curve : c.curves) {
    vertices.insert(vertices.end(), curve.vertices.begin(), curve.vertices.end());
    offsets.push_back(static_cast<std::int64_t>(vertices.size()));
    kinds.push_back(static_cast<std::uint8_t>(curve.kind));
    closed.push_back(curve.closed);
  }
  py::dict d;
  d["positions"] = rows_of(c.positions);
  d["vertices"] = array_of(vertices);
  d["offsets"] = array_of(offsets);
  d["kinds"] = array_of(kinds);
  d["closed"] = bools_of(closed, closed.size());
  d["spacing"] = c.spacing;
  if (!c.geometry.empty()) {  // what the faces beside each curve are (curve_geometry.hpp)
    py::array_t<std::int64_t> faces({static_cast<py::ssize_t>(c.geometry.size()), py::ssize_t{2}});
    std::vector<double> dihedral;
    std::vector<std::uint8_t> convexity;
    std::int64_t* f = faces.mutable_data();
    for (const sl::CurveGeometry& g : c.geometry) {
      *f++ = g.face_a, *f++ = g.face_b;
      dihedral.push_back(g.dihedral_deg);
      convexity.push_back(static_cast<std::uint8_t>(g.convexity));
    }
    d["faces"] = faces;
    d["dihedral"] = array_of(dihedral);
    d["convexity"] = array_of(convexity);
  }
  if (!c.side_normal_a.empty()) {
    py::array_t<double> n({static_cast<py::ssize_t>(c.positions.size()), py::ssize_t{6}});
    double* out = n.mutable_data();
    for (std::size_t i = 0; i < c.positions.size(); ++i)
      for (const sl::Vec3* v : {&c.side_normal_a[i], &c.side_normal_b[i]}) *out++ = v->x(), *out++ = v->y(), *out++ = v->z();
    d["side_normals"] = n;
  }
  return d;
}

sl::Curves curves_from_dict(const py::dict& d) {
  sl::Curves c;
  c.positions = to_cloud(d["positions"], "positions").points;
  const auto vertices = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(d["vertices"]);
  const auto offsets = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(d["offsets"]);
  const auto kinds = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(d["kinds"]);
  const auto closed = py::array_t<bool, py::array::c_style | py::array::forcecast>::ensure(d["closed"]);
  if (!vertices || !offsets || !kinds || !closed || offsets.size() < 1 || kinds.size() != offsets.size() - 1 ||
      closed.size() != offsets.size() - 1)
    throw py::value_error("lines: vertices, offsets (curves + 1), kinds and closed (one per curve) do not agree");
  const std::int64_t* off = offsets.data();
  for (py::ssize_t i = 0; i + 1 < offsets.size(); ++i) {
    if (off[i] < 0 || off[i + 1] < off[i] || off[i + 1] > vertices.size())
      throw py::value_error("lines: offsets must rise from 0 to the number of vertices");
    sl::Curve curve;
    for (std::int64_t j = off[i]; j < off[i + 1]; ++j) {
      const std::int64_t v = vertices.data()[j];
      if (v < 0 || static_cast<std::size_t>(v) >= c.positions.size())
        throw py::value_error("lines: vertex index " + std::to_string(v) + " out of range");
      curve.vertices.push_back(static_cast<std::uint32_t>(v));
    }
    const std::int64_t kind = kinds.data()[i];
    if (kind < 0 || kind > 2) throw py::value_error("lines: kind " + std::to_string(kind) + " is not 0, 1 or 2");
    curve.kind = static_cast<sl::CurveKind>(kind);
    curve.closed = closed.data()[i];
    c.curves.push_back(std::move(curve));
  }
  if (d.contains("spacing")) c.spacing = d["spacing"].cast<double>();
  if (d.contains("faces") && !d["faces"].is_none()) {
    const auto faces = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(d["faces"]);
    const auto dihedral = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d["dihedral"]);
    const auto convexity = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(d["convexity"]);
    const auto n = static_cast<py::ssize_t>(c.curves.size());
    if (!faces || !dihedral || !convexity || faces.size() != 2 * n || dihedral.size() != n || convexity.size() != n)
      throw py::value_error("lines: faces (curves x 2), dihedral and convexity (one per curve) do not agree");
    for (py::ssize_t i = 0; i < n; ++i) {
      sl::CurveGeometry g;
      const std::int64_t a = faces.data()[2 * i], b = faces.data()[2 * i + 1], k = convexity.data()[i];
      if (a < -1 || b < -1 || a > INT32_MAX || b > INT32_MAX || k < 0 || k > 2)
        throw py::value_error("lines: a face id below -1 or a convexity not 0, 1 or 2");
      g.face_a = static_cast<std::int32_t>(a), g.face_b = static_cast<std::int32_t>(b);
      g.dihedral_deg = dihedral.data()[i];
      g.convexity = static_cast<sl::Convexity>(k);
      c.geometry.push_back(g);
    }
  }
  if (d.contains("side_normals") && !d["side_normals"].is_none()) {
    const auto n = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(d["side_normals"]);
    if (!n || n.size() != 6 * static_cast<py::ssize_t>(c.positions.size()))
      throw py::value_error("lines: side_normals must be (positions, 6)");
    for (std::size_t i = 0; i < c.positions.size(); ++i) {
      const double* r = n.data() + 6 * i;
      c.side_normal_a.emplace_back(r[0], r[1], r[2]);
      c.side_normal_b.emplace_back(r[3], r[4], r[5]);
    }
  }
  return c;
}

// Python keyword values onto params, each checked for its type; the ranges are Params::validate's.
void apply_keywords(sl::Params& params, const py::dict& keywords) {
  for (const auto& item : keywords) {
    const std::string name = py::str(item.first);
    const py::handle value = item.second;
    bool known = false;
    sl::for_each_param(params, [&](const sl::ParamSpec& spec, auto& field) {
      if (known || python_name(spec.option) != name) return;
      known = true;
      using T = std::decay_t<decltype(field)>;
      const bool is_bool = py::isinstance<py::bool_>(value);
      if constexpr (std::is_same_v<T, bool>) {
        if (!is_bool) throw py::type_error(name + " must be True or False");
        field = value.cast<bool>();
      } else if constexpr (std::is_same_v<T, sl::SmoothMethod>) {
        if (!py::isinstance<py::str>(value) || !sl::smooth_method_from_string(value.cast<std::string>(), field))
          throw py::value_error(std::string(spec.option) + " must be " + std::string(spec.rule) + " (got " +
                                std::string(py::repr(value)) + ")");
      } else if constexpr (std::is_integral_v<T>) {
        if (is_bool || !py::isinstance<py::int_>(value)) throw py::type_error(name + " must be a whole number");
        const long long v = value.cast<long long>();
        if (v < std::numeric_limits<T>::min() || v > std::numeric_limits<T>::max())
          throw py::value_error(name + " is too large");
        field = static_cast<T>(v);
      } else {
        if (is_bool || !(py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)))
          throw py::type_error(name + " must be a number");
        field = value.cast<double>();
      }
      sl::imply_given(params, spec.key);
    });
    if (!known)
      throw py::type_error("detect() got an unexpected keyword argument '" + name +
                           "' (sharplines.parameters() lists them)");
  }
}

py::dict labels_and_lines(const sl::Detection& d, std::size_t n) {
  py::dict out;
  out["lines"] = curves_to_dict(d.curves);
  out["normals"] = rows_of(d.labels.normals);
  out["variation"] = array_of(d.labels.variation);
  out["cluster"] = array_of(d.labels.clustering.label);
  out["cluster_size"] = array_of(d.labels.clustering.size);
  out["border"] = bools_of(d.labels.border, n);
  out["outlier"] = bools_of(d.labels.outlier, n);
  std::vector<std::int64_t> first(n);
  for (std::size_t i = 0; i < n; ++i) first[i] = d.labels.first_copy.empty() ? static_cast<std::int64_t>(i) : d.labels.first_copy[i];
  out["first_copy"] = array_of(first);
  out["report"] = d.report.to_json();
  // The graphs of steps 2-7 in input coordinates: per vertex its position, cluster size and
  // large flag; its edges as index pairs (what --stages writes and the viewer's keys 1-6 show).
  py::dict stages;
  for (const sl::GraphStages::Stage& stage : d.stages) {
    const sl::ClusterGraph& g = stage.graph();
    std::vector<sl::Vec3> positions;
    for (const sl::Vec3& p : g.position) positions.push_back(p + d.origin);
    const auto edges = g.edges();
    py::array_t<std::int64_t> pairs({static_cast<py::ssize_t>(edges.size()), py::ssize_t{2}});
    std::int64_t* e = pairs.mutable_data();
    for (const auto& [a, b] : edges) *e++ = a, *e++ = b;
    py::dict graph;
    graph["positions"] = rows_of(positions);
    graph["edges"] = pairs;
    graph["size"] = array_of(g.size);
    graph["large"] = bools_of(g.large, g.vertex_count());
    stages[py::str(stage.name)] = graph;
  }
  out["stages"] = stages;
  return out;
}

// The run, with the GIL released. The callback (every block of points, on this thread) takes
// the GIL back to let Python look at its signals (Ctrl-C) and to call the user's progress; a
// Python exception there, or a False, stops the run, and is raised once it has unwound.
py::dict detect(const py::handle& points, const py::dict& keywords, const std::optional<std::string>& config_text,
                const std::string& config_name, const py::object& progress, const std::string& name, bool force) {
  sl::PointCloud cloud = to_cloud(points, name);
  const std::size_t points_count = cloud.size();  // the cloud is handed to detect
  sl::Params params;
  if (config_text) params = sl::params_from_json(*config_text, config_name);
  apply_keywords(params, keywords);
  // The command line's memory check (resources.hpp), so that a cloud too large for the
  // machine is refused before the run allocates for it, with the command line's message, as
  // MemoryError; force=True runs anyway (without the command line's address-space cap: a
  // Python process is not ours to limit).
  if (!force) {
    params.validate();
    const sl::MemoryRoom room = sl::memory_room();
    try {
      sl::check_memory(name, cloud.size(), params, sl::RunShape{}, room.available, room.held);
    } catch (const sl::InputError& e) {
      std::string what = e.what();
      const std::size_t hint = what.find("; --force");
      if (hint != std::string::npos) what = what.substr(0, hint) + "; force=True runs anyway (README, \"Limits\")";
      PyErr_SetString(PyExc_MemoryError, what.c_str());
      throw py::error_already_set();
    }
  }
  std::optional<py::error_already_set> raised;
  bool declined = false;
  const sl::DetectProgress relay = [&](std::string_view stage, std::size_t done, std::size_t total) {
    py::gil_scoped_acquire gil;
    try {
      if (PyErr_CheckSignals() != 0) throw py::error_already_set();
      if (!progress.is_none()) {
        // Only a false value stops the run: a callback returning None (print, a logger) goes on.
        const py::object answer = progress(std::string(stage), done, total);
        if (!answer.is_none() && PyObject_IsTrue(answer.ptr()) == 0) declined = true;
      }
    } catch (py::error_already_set& e) {
      raised.emplace(std::move(e));
    }
    return !raised && !declined;
  };
  sl::Detection d;
  try {
    py::gil_scoped_release release;
    d = sl::detect(std::move(cloud), params, relay, name);  // its points freed early: 24 bytes a point
  } catch (const sl::Cancelled& e) {
    if (raised) throw std::move(*raised);
    throw;
  }
  return labels_and_lines(d, points_count);
}

py::list parameters() {
  py::list out;
  const sl::Params defaults;
  sl::for_each_param(defaults, [&](const sl::ParamSpec& spec, const auto& value) {
    using T = std::decay_t<decltype(value)>;
    py::dict p;
    p["name"] = python_name(spec.option);
    p["key"] = std::string(spec.key);
    p["option"] = std::string(spec.option);
    if constexpr (std::is_same_v<T, sl::SmoothMethod>) p["default"] = std::string(sl::to_string(value));
    else p["default"] = value;
    p["type"] = std::is_same_v<T, bool> ? "bool" : std::is_same_v<T, sl::SmoothMethod> ? "str" : std::is_integral_v<T> ? "int" : "float";
    p["rule"] = std::string(spec.rule);
    p["help"] = std::string(spec.help);
    p["scope"] = spec.scope == sl::ParamScope::segment ? "segment" : "detect";
    out.append(p);
  });
  return out;
}

// make(mesh) on the mesh read from `path`, with the GIL released; the options are checked
// before, so an InputError of make's is the mesh's and names its file, as `sample` says it.
template <class Make>
auto from_mesh(const std::string& path, Make&& make) {
  py::gil_scoped_release release;
  const sl::TriangleMesh mesh = sl::read_mesh(path);
  try {
    return make(mesh);
  } catch (const sl::InputError& e) {
    throw sl::InputError(path, e.reason());
  }
}

py::dict shape_to_dict(const sl::PointCloud& cloud, const sl::Curves& gt, double spacing) {
  py::dict d;
  d["points"] = rows_of(cloud.points);
  d["ground_truth"] = curves_to_dict(gt);
  d["spacing"] = spacing;
  return d;
}

py::dict eval_to_dict(const sl::EvalResult& r) {
  const auto stats = [](const sl::GraphStats& g) {
    py::dict d;
    d["vertices"] = g.vertices, d["edges"] = g.edges, d["endpoints"] = g.endpoints;
    d["junctions"] = g.junctions, d["components"] = g.components, d["cycles"] = g.cycles;
    return d;
  };
  py::dict d;
  d["tolerance"] = r.tolerance, d["precision"] = r.precision, d["recall"] = r.recall, d["f1"] = r.f1;
  d["chamfer"] = r.chamfer, d["hausdorff"] = r.hausdorff, d["spacing"] = r.spacing;
  d["chamfer_s"] = r.chamfer_s, d["hausdorff_s"] = r.hausdorff_s;
  d["predicted_length"] = r.predicted_length, d["gt_length"] = r.gt_length;
  d["ambiguous_length"] = r.ambiguous_length, d["ambiguous_share"] = r.ambiguous_share;
  d["predicted"] = stats(r.predicted), d["ground_truth"] = stats(r.ground_truth);
  return d;
}

}  // namespace

PYBIND11_MODULE(_sharplines, m) {
  m.doc() = "sharplines' C++ library on numpy arrays; import sharplines instead";
  // The library's bad input (a file, a point set, a parameter) is a ValueError with the
  // message the command line prints.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sl::InputError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  static py::exception<sl::Cancelled> cancelled(m, "Cancelled", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const sl::Cancelled& e) {
      cancelled(e.what());
    }
  });

  m.def("detect", &detect, py::arg("points"), py::arg("keywords"), py::arg("config_text"), py::arg("config_name"),
        py::arg("progress"), py::arg("name"), py::arg("force"));
  m.def("parameters", &parameters);
  m.def("read_points", [](const std::string& path, const std::string& format, bool strict) {
    sl::ReadOptions o;
    o.format = format;
    o.strict = strict;
    sl::PointCloud cloud;
    {
      py::gil_scoped_release release;
      cloud = sl::read_points(path, o);
    }
    return rows_of(cloud.points);
  }, py::arg("path"), py::arg("format"), py::arg("strict"));
  m.def("generate", [](const std::string& shape, std::size_t points, double noise, std::uint64_t seed,
                       const std::string& sampling, bool equal_radii) {
    sl::SynthOptions o{.points = points, .noise = noise, .seed = seed, .sampling = sl::sampling_from_name(sampling),
                       .equal_radii = equal_radii};
    const sl::SynthShape s = sl::generate_shape(shape, o);
    py::dict d = shape_to_dict(s.cloud, s.ground_truth, s.spacing);
    d["normals"] = rows_of(s.normals);
    return d;
  });
  m.def("sample", [](const std::string& mesh_path, std::size_t points, double noise, std::uint64_t seed,
                     const std::string& sampling, double sharp_angle, double ambiguous_angle) {
    sl::MeshSampleOptions o;
    o.points = points, o.noise = noise, o.seed = seed, o.sampling = sl::sampling_from_name(sampling);
    o.creases.sharp_angle = sharp_angle, o.creases.ambiguous_angle = ambiguous_angle;
    sl::check_sample_options(o);
    const sl::MeshSample s = from_mesh(mesh_path, [&](const sl::TriangleMesh& mesh) { return sl::sample_mesh(mesh, o); });
    return shape_to_dict(s.cloud, s.ground_truth, s.spacing);
  });
  m.def("scan", [](const std::string& mesh_path, std::size_t points, int views, const py::object& positions,
                   double range_noise, double mixed_pixels, double misregistration, double max_incidence,
                   double distance, std::uint64_t seed, double sharp_angle, double ambiguous_angle) {
    sl::ScanOptions o;
    o.points = points, o.views = views, o.range_noise = range_noise, o.mixed_pixels = mixed_pixels;
    o.misregistration = misregistration, o.max_incidence_deg = max_incidence, o.distance = distance, o.seed = seed;
    o.creases.sharp_angle = sharp_angle, o.creases.ambiguous_angle = ambiguous_angle;
    if (!positions.is_none()) o.positions = to_cloud(positions, "positions").points;
    sl::check_scan_options(o);
    const sl::ScanResult r = from_mesh(mesh_path, [&](const sl::TriangleMesh& mesh) { return sl::scan_mesh(mesh, o); });
    py::dict d = shape_to_dict(r.sample.cloud, r.sample.ground_truth, r.sample.spacing);
    d["view"] = array_of(r.view);
    d["mixed"] = bools_of(r.mixed, r.mixed.size());
    d["positions"] = rows_of(r.positions);
    return d;
  });
  m.def("evaluate", [](const py::dict& predicted, const py::dict& gt, double tolerance, const std::string& which) {
    sl::EvalOptions o;
    o.tolerance = tolerance;
    if (which == "sharp") o.which = sl::CurveKind::sharp;
    else if (which == "border") o.which = sl::CurveKind::border;
    else if (which != "all") throw py::value_error("which must be 'all', 'sharp' or 'border' (got '" + which + "')");
    const sl::Curves p = curves_from_dict(predicted), g = curves_from_dict(gt);
    sl::EvalResult r;
    {
      py::gil_scoped_release release;
      r = sl::evaluate_curves(p, g, o);
    }
    return eval_to_dict(r);
  });
  m.def("write_lines", [](const std::string& path, const py::dict& lines, const std::string& precision) {
    sl::WriteOptions o;
    if (precision == "float") o.precision = sl::Precision::float32;
    else if (precision == "double") o.precision = sl::Precision::float64;
    else if (precision != "auto") throw py::value_error("precision must be 'auto', 'float' or 'double' (got '" + precision + "')");
    const sl::Curves c = curves_from_dict(lines);
    py::gil_scoped_release release;
    sl::write_curves(path, c, o);
  });
  m.def("read_lines", [](const std::string& path) { return curves_to_dict(sl::read_curves(path)); });
}
