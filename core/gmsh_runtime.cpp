#include "core/gmsh_runtime.hpp"

#include <dlfcn.h>
#include <gmshc.h>  // the C API's declarations, for their types: the library itself is opened below

#include <stdexcept>

#include "core/model.hpp"

namespace hexpen::core {

namespace {

// Gmsh's library, opened once; HEXPEN_GMSH_LIBRARY (core/CMakeLists.txt) is its soname.
void* library() {
  static void* const handle = [] {
    void* h = dlopen(HEXPEN_GMSH_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    if (!h) throw ModelError(std::string("cannot load Gmsh (" HEXPEN_GMSH_LIBRARY "): ") + dlerror());
    return h;
  }();
  return handle;
}

template <class Function>
Function* symbol(const char* name) {
  void* p = dlsym(library(), name);
  if (!p) throw ModelError(std::string("Gmsh's library has no ") + name);
  return reinterpret_cast<Function*>(p);
}

// The C function `name` of Gmsh, looked up on its first call.
#define GMSH_C(name)                                                                 \
  ([]() -> decltype(&::name) {                                                       \
    static decltype(&::name) const function = symbol<decltype(::name)>(#name);       \
    return function;                                                                 \
  }())

std::string last_error() {
  char* text = nullptr;
  int ierr = 0;
  GMSH_C(gmshLoggerGetLastError)(&text, &ierr);
  std::string out = text ? text : "";
  GMSH_C(gmshFree)(text);
  return out;
}

void check(int ierr) {
  if (ierr == 0) return;
  const std::string why = last_error();
  throw std::runtime_error(why.empty() ? "Gmsh reported an error" : why);
}

// A C array Gmsh allocated, copied and freed.
template <class T>
std::vector<T> taken(T* data, std::size_t n) {
  std::vector<T> out(data, data + n);
  GMSH_C(gmshFree)(data);
  return out;
}

gmsh_api::vectorpair pairs_taken(int* data, std::size_t n) {
  const std::vector<int> flat = taken(data, n);
  gmsh_api::vectorpair out;
  for (std::size_t i = 0; i + 1 < flat.size(); i += 2) out.push_back({flat[i], flat[i + 1]});
  return out;
}

// An array of arrays Gmsh allocated.
std::vector<std::vector<std::size_t>> nested_taken(std::size_t** data, std::size_t* sizes, std::size_t n) {
  std::vector<std::vector<std::size_t>> out;
  for (std::size_t i = 0; i < n; ++i) out.push_back(taken(data[i], sizes[i]));
  GMSH_C(gmshFree)(data);
  GMSH_C(gmshFree)(sizes);
  return out;
}

void start_gmsh() {
  int ierr = 0;
  GMSH_C(gmshInitialize)(0, nullptr, /*readConfigFiles=*/0, &ierr);
  check(ierr);
  gmsh_api::option::setNumber("General.Terminal", 0);
  gmsh_api::option::setNumber("General.NumThreads", 1);
}

}  // namespace

std::unique_lock<std::mutex> lock_gmsh() {
  static std::mutex m;
  std::unique_lock lock(m);
  static bool ready = false;
  if (!ready) {
    start_gmsh();
    ready = true;
  }
  return lock;
}

void restart_gmsh(const std::unique_lock<std::mutex>&) {
  int ierr = 0;
  GMSH_C(gmshFinalize)(&ierr);
  start_gmsh();
}

namespace gmsh_api {

void clear() {
  int ierr = 0;
  GMSH_C(gmshClear)(&ierr);
  check(ierr);
}

void open(const std::string& file) {
  int ierr = 0;
  GMSH_C(gmshOpen)(file.c_str(), &ierr);
  check(ierr);
}

void logger::getLastError(std::string& error) { error = last_error(); }

void option::setNumber(const std::string& name, double value) {
  int ierr = 0;
  GMSH_C(gmshOptionSetNumber)(name.c_str(), value, &ierr);
  check(ierr);
}

void model::add(const std::string& name) {
  int ierr = 0;
  GMSH_C(gmshModelAdd)(name.c_str(), &ierr);
  check(ierr);
}

void model::getEntities(vectorpair& dimTags, int dim) {
  int* data = nullptr;
  std::size_t n = 0;
  int ierr = 0;
  GMSH_C(gmshModelGetEntities)(&data, &n, dim, &ierr);
  check(ierr);
  dimTags = pairs_taken(data, n);
}

void model::getParametrizationBounds(int dim, int tag, std::vector<double>& min, std::vector<double>& max) {
  double *lo = nullptr, *hi = nullptr;
  std::size_t n_lo = 0, n_hi = 0;
  int ierr = 0;
  GMSH_C(gmshModelGetParametrizationBounds)(dim, tag, &lo, &n_lo, &hi, &n_hi, &ierr);
  check(ierr);
  min = taken(lo, n_lo), max = taken(hi, n_hi);
}

void model::getValue(int dim, int tag, const std::vector<double>& parametricCoord, std::vector<double>& coord) {
  std::vector<double> at = parametricCoord;  // the C API takes it as non-const
  double* data = nullptr;
  std::size_t n = 0;
  int ierr = 0;
  GMSH_C(gmshModelGetValue)(dim, tag, at.data(), at.size(), &data, &n, &ierr);
  check(ierr);
  coord = taken(data, n);
}

void model::mesh::clear(const vectorpair& dimTags) {
  std::vector<int> flat;
  for (const auto& [dim, tag] : dimTags) flat.push_back(dim), flat.push_back(tag);
  int ierr = 0;
  GMSH_C(gmshModelMeshClear)(flat.data(), flat.size(), &ierr);
  check(ierr);
}

void model::mesh::generate(int dim) {
  int ierr = 0;
  GMSH_C(gmshModelMeshGenerate)(dim, &ierr);
  check(ierr);
}

void model::mesh::getElements(std::vector<int>& elementTypes, std::vector<std::vector<std::size_t>>& elementTags,
                              std::vector<std::vector<std::size_t>>& nodeTags, int dim, int tag) {
  int* types = nullptr;
  std::size_t n_types = 0;
  std::size_t **elements = nullptr, *n_elements = nullptr, n_element_lists = 0;
  std::size_t **nodes = nullptr, *n_nodes = nullptr, n_node_lists = 0;
  int ierr = 0;
  GMSH_C(gmshModelMeshGetElements)(&types, &n_types, &elements, &n_elements, &n_element_lists, &nodes, &n_nodes,
                                   &n_node_lists, dim, tag, &ierr);
  check(ierr);
  elementTypes = taken(types, n_types);
  elementTags = nested_taken(elements, n_elements, n_element_lists);
  nodeTags = nested_taken(nodes, n_nodes, n_node_lists);
}

void model::mesh::getElementsByType(int elementType, std::vector<std::size_t>& elementTags,
                                    std::vector<std::size_t>& nodeTags, int tag) {
  std::size_t *elements = nullptr, *nodes = nullptr;
  std::size_t n_elements = 0, n_nodes = 0;
  int ierr = 0;
  GMSH_C(gmshModelMeshGetElementsByType)(elementType, &elements, &n_elements, &nodes, &n_nodes, tag, 0, 1, &ierr);
  check(ierr);
  elementTags = taken(elements, n_elements), nodeTags = taken(nodes, n_nodes);
}

void model::mesh::getNodes(std::vector<std::size_t>& nodeTags, std::vector<double>& coord,
                           std::vector<double>& parametricCoord, int dim, int tag, bool includeBoundary,
                           bool returnParametricCoord) {
  std::size_t* tags = nullptr;
  double *xyz = nullptr, *uvw = nullptr;
  std::size_t n_tags = 0, n_xyz = 0, n_uvw = 0;
  int ierr = 0;
  GMSH_C(gmshModelMeshGetNodes)(&tags, &n_tags, &xyz, &n_xyz, &uvw, &n_uvw, dim, tag, includeBoundary,
                                returnParametricCoord, &ierr);
  check(ierr);
  nodeTags = taken(tags, n_tags), coord = taken(xyz, n_xyz), parametricCoord = taken(uvw, n_uvw);
}

void model::mesh::setTransfiniteCurve(int tag, int numNodes) {
  int ierr = 0;
  GMSH_C(gmshModelMeshSetTransfiniteCurve)(tag, numNodes, "Progression", 1.0, &ierr);
  check(ierr);
}

void model::occ::importShapesNativePointer(const void* shape, vectorpair& outDimTags, bool highestDimOnly) {
  int* data = nullptr;
  std::size_t n = 0;
  int ierr = 0;
  GMSH_C(gmshModelOccImportShapesNativePointer)(shape, &data, &n, highestDimOnly, &ierr);
  check(ierr);
  outDimTags = pairs_taken(data, n);
}

void model::occ::synchronize() {
  int ierr = 0;
  GMSH_C(gmshModelOccSynchronize)(&ierr);
  check(ierr);
}

}  // namespace gmsh_api
}  // namespace hexpen::core
