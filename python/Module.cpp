// The Python module `volt` (docs/python.md): the API of api/ in Python's terms - volumes as numpy
// arrays and back, voxelizing, models, textures, scans, scenes and renders into arrays. Volt's
// work runs with the GIL released; its errors are volt.Error with Volt's one-line message.
#include "api/Meshes.h"
#include "api/Models.h"
#include "api/Rendering.h"
#include "api/Scans.h"
#include "api/Volumes.h"
#include "api/Voxelize.h"
#include "util/Cancel.h"
#include "util/CpuPath.h"
#include "util/PngWriter.h"
#include "util/Progress.h"
#include "voxelize/Filter.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/eval.h>
#include <pybind11/stl/filesystem.h>

#include <unistd.h>

#include <atomic>
#include <csignal>
#include <mutex>
#include <optional>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>

namespace py = pybind11;
using namespace pybind11::literals;

namespace volt::python {
namespace {

using Triple = std::array<double, 3>;

// A dense array of the API as a numpy array indexed [i, j, k] (x first), owning its values.
py::array numpyOf(api::DenseArray&& d) {
    auto* values = new std::vector<float>(std::move(d.values));
    py::capsule owner(values, [](void* v) { delete static_cast<std::vector<float>*>(v); });
    const auto c = py::ssize_t(d.channels) * py::ssize_t(sizeof(float));
    std::vector<py::ssize_t> shape{py::ssize_t(d.size[0]), py::ssize_t(d.size[1]), py::ssize_t(d.size[2])};
    std::vector<py::ssize_t> strides{c, c * shape[0], c * shape[0] * shape[1]};
    if (d.channels > 1) shape.push_back(d.channels), strides.push_back(sizeof(float));
    return py::array(py::dtype::of<float>(), shape, strides, values->data(), owner);
}

// A numpy array of any real dtype and strides as the API's dense array, x fastest.
api::DenseArray denseOf(const py::array& input, int channels, double voxelSize, const Triple& origin,
                        const char* name) {
    if (input.ndim() != (channels == 1 ? 3 : 4) || (channels > 1 && input.shape(3) != channels))
        throw py::type_error(std::string(name) + " must be a " + (channels == 1 ? "3-D array" : "(nx, ny, nz, 3) array"));
    const char kind = input.dtype().kind();
    if (kind != 'f' && kind != 'i' && kind != 'u' && kind != 'b')
        throw py::type_error(std::string(name) + " must hold numbers, not dtype " + std::string(py::str(input.dtype())));
    // One copy, by numpy, straight into the order Volt stores (x fastest, channels interleaved),
    // converting the type on the way.
    api::DenseArray d;
    d.channels = channels;
    std::vector<py::ssize_t> shape, strides;
    py::ssize_t stride = py::ssize_t(sizeof(float)) * channels;
    for (int a = 0; a < 3; ++a) {
        d.size[std::size_t(a)] = input.shape(a);
        shape.push_back(input.shape(a)), strides.push_back(stride);
        stride *= input.shape(a);
    }
    if (channels > 1) shape.push_back(channels), strides.push_back(sizeof(float));
    d.values.resize(std::size_t(input.size()));
    const py::capsule borrowed(d.values.data(), [](void*) {});  // the vector keeps the memory
    const py::array target(py::dtype::of<float>(), shape, strides, d.values.data(), borrowed);
    py::module_::import("numpy").attr("copyto")(target, input, "casting"_a = "unsafe");
    d.worldFromIndex = {voxelSize, 0, 0, origin[0], 0, voxelSize, 0, origin[1], 0, 0, voxelSize, origin[2], 0, 0, 0, 1};
    return d;
}

VolumeKind kindNamed(const std::string& kind) {
    if (kind == "scalar") return VolumeKind::Scalar;
    if (kind == "sampled") return VolumeKind::Sampled;
    if (kind == "levelset") return VolumeKind::LevelSet;
    throw py::value_error("kind must be 'scalar', 'sampled' or 'levelset', not '" + kind + "'");
}

// Runs Volt's work without the GIL, so that other Python threads go on.
template <typename F>
auto released(F&& f) {
    py::gil_scoped_release free;
    return f();
}

// Ctrl-C during Volt's work: Python's handler cannot run while Volt holds the thread, so a
// handler of Volt's asks the work to stop (util/Cancel.h) - a render at its next tile, a sampler
// at its next block - and KeyboardInterrupt is raised once Python has the thread back.
extern "C" void noteInterrupt(int) { requestCancel(); }

// progress(fraction) for work that reports through util/Progress.h (the samplers): called with
// the GIL from the working threads; an exception it raises stops the work and is raised instead.
struct Observed {
    std::optional<py::error_already_set> raised;
    explicit Observed(const py::object& progress) {
        if (progress.is_none()) return;
        setProgressObserver([this, progress](const std::string&, double fraction) {
            py::gil_scoped_acquire gil;
            if (raised) return;
            try {
                progress(fraction);
            } catch (py::error_already_set& e) {
                raised = std::move(e);
                requestCancel();
            }
        });
    }
    ~Observed() { setProgressObserver({}); }
};

template <typename F>
auto interruptible(F&& f, Observed* observed = nullptr) {
    clearCancel();
    struct sigaction mine {}, previous{};
    mine.sa_handler = noteInterrupt;
    sigemptyset(&mine.sa_mask);
    sigaction(SIGINT, &mine, &previous);
    struct Restore {
        struct sigaction& previous;
        ~Restore() { sigaction(SIGINT, &previous, nullptr); }
    };
    Restore restore{previous};
    auto interrupt = [observed] {
        clearCancel();
        if (observed && observed->raised) return std::move(*observed->raised);
        PyErr_SetNone(PyExc_KeyboardInterrupt);
        return py::error_already_set();
    };
    try {
        auto result = released(f);
        if (cancelRequested()) throw interrupt();  // a render stopped at a tile
        return result;
    } catch (const Cancelled&) {  // a sampler stopped; the GIL is held again here
        if (cancelRequested()) throw interrupt();
        throw;
    }
}

// An image as linear RGBA floats, (height, width, 4): what volt render writes to an EXR.
struct PyImage {
    py::array_t<float> rgba;

    explicit PyImage(const Image& image) : rgba({py::ssize_t(image.height), py::ssize_t(image.width), py::ssize_t(4)}) {
        auto out = rgba.mutable_unchecked<3>();
        for (int y = 0; y < image.height; ++y)
            for (int x = 0; x < image.width; ++x) {
                const float* p = image.pixel(x, y);
                for (int c = 0; c < 3; ++c) out(y, x, c) = p[c];
                out(y, x, 3) = image.alpha[std::size_t(y) * std::size_t(image.width) + std::size_t(x)];
            }
    }
    // A PNG of it, as volt render writes one (8-bit sRGB), for Jupyter.
    py::bytes png() const {
        const auto in = rgba.unchecked<3>();
        const int h = int(in.shape(0)), w = int(in.shape(1));
        std::vector<unsigned char> bytes(std::size_t(w) * std::size_t(h) * 3);
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < 3; ++c) bytes[(std::size_t(y) * std::size_t(w) + std::size_t(x)) * 3 + std::size_t(c)] = srgbByte(in(y, x, c));
        char name[] = "/tmp/volt-png-XXXXXX";
        const int fd = mkstemp(name);
        if (fd < 0) throw Error("cannot make a temporary file for the PNG");
        close(fd);
        writePng(name, w, h, 3, bytes.data());
        std::ifstream file(name, std::ios::binary);
        const std::string data((std::istreambuf_iterator<char>(file)), std::istreambuf_iterator<char>());
        std::remove(name);
        return py::bytes(data);
    }
};

// A Python value as the TOML text of a --set assignment.
std::string tomlOf(const py::handle& v) {
    if (py::isinstance<py::bool_>(v)) return v.cast<bool>() ? "true" : "false";
    if (py::isinstance<py::int_>(v)) return std::string(py::str(v));
    if (py::isinstance<py::float_>(v)) {
        const double x = v.cast<double>();
        if (!std::isfinite(x)) throw py::value_error("a scene value must be finite");
        return std::string(py::repr(v));
    }
    if (py::isinstance<py::str>(v)) {
        std::string out = "\"";
        for (const char c : v.cast<std::string>()) {
            if (c == '"' || c == '\\') out += '\\';
            if (c == '\n') throw py::value_error("a scene string may not hold a newline");
            out += c;
        }
        return out + "\"";
    }
    if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
        std::string out = "[";
        for (const py::handle& item : v) out += (out.size() > 1 ? ", " : "") + tomlOf(item);
        return out + "]";
    }
    throw py::type_error("a scene value is a bool, a number, a string or a list of them, not " +
                         std::string(py::str(v.get_type().attr("__name__"))));
}

// A model's or texture's argument: its text, or a path (str or os.PathLike) to its file.
std::string textOrPath(const py::object& arg, const char* name) {
    if (py::isinstance<py::str>(arg)) return arg.cast<std::string>();
    if (py::hasattr(arg, "__fspath__")) return py::str(arg.attr("__fspath__")()).cast<std::string>();
    throw py::type_error(std::string(name) + " must be a str (the text or a file's path) or a path, not " +
                         std::string(py::str(arg.get_type().attr("__name__"))));
}

api::SceneFile openScene(const py::object& sceneOrPath) {
    return api::SceneFile::open(py::cast<std::filesystem::path>(sceneOrPath));
}

}  // namespace
}  // namespace volt::python

PYBIND11_MODULE(volt, m) {
    using namespace volt;
    using namespace volt::python;
    m.doc() = "Volt: volume graphics and volumetric ray tracing. Volumes as numpy arrays, meshes and "
              "CSG models voxelized, solid textures, scans imported, scenes rendered into arrays.";
    py::register_exception<volt::Error>(m, "Error");

    py::class_<Volume>(m, "Volume", "A volume: a density grid, an optional color grid, one transform.")
        .def("write", [](const Volume& v, const std::filesystem::path& path) { released([&] { api::writeVolume(v, path); }); },
             "path"_a, "Writes the volume to a .vdb file (atomically: a temporary renamed into place).")
        .def_property_readonly("voxel_size", [](const Volume& v) {
            const auto s = v.transform().voxelSize();
            return Triple{s[0], s[1], s[2]};
        }, "World units per voxel along x, y and z.")
        .def_property_readonly("origin", [](const Volume& v) {
            const auto o = v.transform().indexToWorld(openvdb::Vec3d(0.0));
            return Triple{o[0], o[1], o[2]};
        }, "The world position of the center of voxel [0, 0, 0].")
        .def_property_readonly("index_box", [](const Volume& v) {
            const openvdb::CoordBBox b = v.density->evalActiveVoxelBoundingBox();
            return std::make_pair(std::array<int, 3>{b.min()[0], b.min()[1], b.min()[2]},
                                  std::array<int, 3>{b.max()[0], b.max()[1], b.max()[2]});
        }, "The active voxels' index box, (min, max), both inclusive.")
        .def_property_readonly("world_box", [](const Volume& v) {
            const openvdb::BBoxd b = v.transform().indexToWorld(v.density->evalActiveVoxelBoundingBox());
            return std::make_pair(Triple{b.min()[0], b.min()[1], b.min()[2]}, Triple{b.max()[0], b.max()[1], b.max()[2]});
        }, "The world box of the active voxels, (min, max).")
        .def_property_readonly("kind", [](const Volume& v) { return std::string(toString(v.kind)); },
                               "'sampled' (a modeled object), 'scalar' (data) or 'levelset'.")
        .def_property_readonly("grids", [](const Volume& v) {
            std::vector<std::string> g{"density"};
            if (v.color) g.emplace_back("color");
            return g;
        }, "The grids' names: 'density', and 'color' where there is one.")
        .def("write_mesh", [](const Volume& v, const std::filesystem::path& path, std::optional<double> isovalue,
                              double adaptivity, bool color) {
            IsosurfaceMeshOptions o;
            o.isovalue = isovalue, o.adaptivity = adaptivity, o.color = color;
            const api::MeshCounts n = released([&] { return api::writeIsosurface(v, path, o); });
            return py::make_tuple(n.vertices, n.triangles);
        }, "path"_a, "isovalue"_a = py::none(), "adaptivity"_a = 0.0, "color"_a = true,
             "The isosurface as a triangle mesh (.obj, .ply, .glb, .gltf), as `volt mesh` writes it;\n"
             "returns (vertices, triangles).")
        .def("to_numpy", [](const Volume& v, const std::string& grid) {
            return numpyOf(released([&] { return api::toDense(v, grid); }));
        }, "grid"_a = "density",
             "The grid over its active index box as a float32 array indexed [i, j, k] (x first);\n"
             "the color grid as (nx, ny, nz, 3). Its first element is voxel index_box[0].")
        .def_static("from_numpy", [](const py::array& array, double voxelSize, Triple origin, std::optional<py::array> color,
                                     const std::string& kind) {
            const api::DenseArray d = denseOf(array, 1, voxelSize, origin, "array");
            std::optional<api::DenseArray> c;
            if (color) c = denseOf(*color, 3, voxelSize, origin, "color");
            return released([&] { return api::fromDense(d, c ? &*c : nullptr, kindNamed(kind)); });
        }, "array"_a, "voxel_size"_a = 1.0, "origin"_a = Triple{0, 0, 0}, "color"_a = py::none(), "kind"_a = "scalar",
             "A volume from a 3-D array indexed [i, j, k] of any real dtype and strides (copied once);\n"
             "origin is the world position of the center of voxel [0, 0, 0]; color an (nx, ny, nz, 3)\n"
             "array of linear RGB. Zeros are not stored; NaN or infinity is a volt.Error.");

    m.def("cpu_path", [] { return std::string(cpuPathName(cpuPath())); },
          "The vector path Volt's kernels use: 'baseline', 'sse4', 'avx2' or 'avx512', the widest this\n"
          "CPU runs unless the environment's VOLT_CPU names a narrower one (set before the first call).");
    m.def("read", [](const std::filesystem::path& path) { return released([&] { return api::readVolume(path); }); },
          "path"_a, "Reads a .vdb file (Volt's or another tool's) as a Volume.");
    m.def("describe", [](const std::filesystem::path& path) { return released([&] { return api::describeVolume(path); }); },
          "path"_a, "What `volt info` prints of a .vdb file.");

    m.def("csg", [](const py::object& modelArg, std::optional<double> voxelSize, std::optional<std::string> filter,
                    std::optional<double> filterRadius, bool werror, const py::object& progress) {
        const std::string model = textOrPath(modelArg, "model");
        api::ModelOptions o;
        o.overrides.voxelSize = voxelSize, o.overrides.filter = filter, o.overrides.filterRadius = filterRadius;
        o.werror = werror;
        Observed observed(progress);
        return interruptible([&] { return api::buildModel(model, o).volume; }, &observed);
    }, "model"_a, py::kw_only(), "voxel_size"_a = py::none(), "filter"_a = py::none(), "filter_radius"_a = py::none(),
          "werror"_a = false, "progress"_a = py::none(),
          "A .csg model (a file, or the text itself, as 'sphere(radius = 10)') volume-sampled (docs/csg.md).");

    m.def("texture", [](const Volume& volume, const py::object& textureArg) {
        const std::string texture = textOrPath(textureArg, "texture");
        return interruptible([&] { return api::bakeTexture(volume, texture); });
    }, "volume"_a, "texture"_a, "The volume with a solid texture (a .texture file or its text) baked into its color grid.");

    m.def("voxelize", [](const std::filesystem::path& path, std::optional<int> resolution, std::optional<double> voxelSize,
                         const std::string& filter, std::optional<double> filterRadius, std::optional<double> padding,
                         bool color, std::optional<double> shell, std::optional<double> sheetThickness,
                         const std::string& openParts, std::optional<double> minRadius, const py::object& progress) {
        api::VoxelizeOptions o;
        o.mesh.resolution = resolution, o.mesh.voxelSize = voxelSize;
        o.mesh.filter.kind = filterKindFromString(filter);
        if (filterRadius) o.mesh.filter.radius = *filterRadius;
        o.mesh.paddingVoxels = padding;
        o.mesh.color = color, o.mesh.shell = shell, o.mesh.sheetThickness = sheetThickness, o.minRadius = minRadius;
        if (openParts == "solids")
            o.mesh.openParts = VoxelizeSettings::OpenParts::Solids;
        else if (openParts == "shells")
            o.mesh.openParts = VoxelizeSettings::OpenParts::Shells;
        else if (openParts != "classify")
            throw py::value_error("open_parts is 'classify', 'solids' (--no-sheets) or 'shells' (--open-shells), not '" +
                                  openParts + "'");
        Observed observed(progress);
        return interruptible([&] { return api::voxelize(path, o).volume; }, &observed);
    }, "path"_a, py::kw_only(), "resolution"_a = py::none(), "voxel_size"_a = py::none(), "filter"_a = "box",
          "filter_radius"_a = py::none(), "padding"_a = py::none(), "color"_a = true, "shell"_a = py::none(),
          "sheet_thickness"_a = py::none(), "open_parts"_a = "classify", "min_radius"_a = py::none(), "progress"_a = py::none(),
          "A mesh (OBJ, PLY, STL, OFF, glTF) or a neuron (.swc) volume-sampled, as `volt voxelize`\n"
          "(resolution: voxels along the longest side, 256 unless voxel_size is given; open_parts:\n"
          "'classify', 'solids' as --no-sheets, 'shells' as --open-shells).");

    m.def("import_scan", [](const std::filesystem::path& path, bool normalize, int frame, std::optional<int> select,
                            const std::string& part, std::optional<std::array<std::int64_t, 3>> dims,
                            std::optional<std::string> type, std::optional<Triple> spacing, bool bigEndian,
                            std::size_t headerBytes) {
        ImportOptions o;
        o.values.normalize = normalize, o.frame = frame, o.select = select;
        if (part == "positive")
            o.values.part = ValueOptions::Part::Positive;
        else if (part == "negative")
            o.values.part = ValueOptions::Part::Negative;
        else if (part != "all")
            throw py::value_error("part is 'all', 'positive' or 'negative', not '" + part + "'");
        if (dims) {
            if (!type) throw py::value_error("a raw array needs its type as well as its dims");
            RawLayout raw;
            raw.dims = *dims;
            raw.type = scalarTypeFromString(*type);
            raw.bigEndian = bigEndian, raw.headerBytes = headerBytes;
            if (spacing) raw.spacing = *spacing;
            o.raw = raw;
        } else if (spacing) {
            o.spacing = *spacing;
        }
        return released([&] { return api::importScan(path, o); });
    }, "path"_a, py::kw_only(), "normalize"_a = false, "frame"_a = 0, "select"_a = py::none(), "part"_a = "all",
          "dims"_a = py::none(), "type"_a = py::none(), "spacing"_a = py::none(), "big_endian"_a = false,
          "header_bytes"_a = 0,
          "A scan (NIfTI, Inrimage, SLC, TIFF, Gaussian cube, XSF, DICOM) as a Volume, as `volt import`; a raw\n"
          "array with dims=(x, y, z) and type ('uint8', ..., 'float64').");

    py::class_<PyImage>(m, "Image", "A rendered image: numpy.asarray gives (height, width, 4) float32 linear RGBA.")
        .def("__array__", [](const PyImage& i, py::object) { return i.rgba; }, "dtype"_a = py::none())
        .def_property_readonly("width", [](const PyImage& i) { return i.rgba.shape(1); })
        .def_property_readonly("height", [](const PyImage& i) { return i.rgba.shape(0); })
        .def("_repr_png_", &PyImage::png, "The image as PNG bytes (8-bit sRGB), as volt render writes it.");

    py::class_<api::SceneFile>(m, "Scene", "A scene file (docs/scene-format.md) kept in memory, with its edits.")
        .def(py::init([](const std::filesystem::path& path) { return released([&] { return api::SceneFile::open(path); }); }),
             "path"_a)
        .def_static("from_toml", [](const std::string& text, const std::filesystem::path& baseDir) {
            return api::SceneFile::fromText(text, baseDir);
        }, "text"_a, "base_dir"_a = ".", "A scene from its TOML text; its paths resolve against base_dir.")
        .def("set", [](api::SceneFile& s, const std::string& key, const py::object& value) {
            s.set({key + "=" + tomlOf(value)});
        }, "key"_a, "value"_a, "Sets a key as `volt render --set KEY=VALUE` does: scene.set('camera.fov', 20).")
        .def_property_readonly("frames", &api::SceneFile::frames, "The animation's frames (1 when still).")
        .def_property_readonly("fps", &api::SceneFile::framesPerSecond)
        .def("toml", &api::SceneFile::text, "The document with its edits, as TOML.");

    m.def("render", [](const py::object& sceneOrPath, std::optional<int> width, std::optional<int> height,
                       std::optional<int> samples, std::optional<int> frame, std::optional<int> threads,
                       const py::object& progress) {
        std::optional<api::SceneFile> opened;
        api::SceneFile* scene = nullptr;
        if (py::isinstance<api::SceneFile>(sceneOrPath))
            scene = &sceneOrPath.cast<api::SceneFile&>();
        else
            scene = &opened.emplace(openScene(sceneOrPath));
        api::RenderOptions o;
        o.width = width.value_or(0), o.height = height.value_or(0), o.samples = samples.value_or(0);
        o.threads = threads.value_or(0);
        o.terminalProgress = false;
        // progress(fraction): called with the GIL as tiles finish; an exception it raises stops the render.
        double done = 0.0;  // summed under `calling`, so that the fractions reported rise
        std::mutex calling;
        std::optional<py::error_already_set> raised;
        std::atomic<bool> failed{false};
        o.cancelled = [&] { return failed.load() || cancelRequested(); };
        if (!progress.is_none())
            o.tileDone = [&](const Image& image, const TileRect& r) {
                const double share = double(r.x1 - r.x0) * (r.y1 - r.y0) / (double(image.width) * image.height);
                std::lock_guard lock(calling);
                done += share;
                if (raised) return;
                py::gil_scoped_acquire gil;
                try {
                    progress(std::min(done, 1.0));
                } catch (py::error_already_set& e) {
                    raised = std::move(e);
                    failed = true;
                }
            };
        Image image = interruptible([&] { return api::renderFrame(*scene, frame.value_or(0), o); });
        if (raised) throw std::move(*raised);
        return PyImage(image);
    }, "scene"_a, py::kw_only(), "width"_a = py::none(), "height"_a = py::none(), "samples"_a = py::none(),
          "frame"_a = py::none(), "threads"_a = py::none(), "progress"_a = py::none(),
          "Ray traces a Scene (or a scene file's path) into an Image: width, height and samples over the\n"
          "scene's, frame of its animation (0), threads (every core), progress(fraction) as tiles finish.");

    // A generator over render(): frames first..last (default: every frame).
    py::exec(R"(
def render_frames(scene, first=0, last=None, *, width=None, height=None, samples=None, threads=None, progress=None):
    """Yields the Images of frames first..last (every frame by default) of a Scene or a scene file."""
    if not isinstance(scene, Scene):
        scene = Scene(scene)
    last = scene.frames - 1 if last is None else last
    for f in range(first, last + 1):
        yield render(scene, width=width, height=height, samples=samples, frame=f, threads=threads, progress=progress)
)", m.attr("__dict__"));
}
