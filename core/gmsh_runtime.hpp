#pragma once
// Private to core/: Gmsh, opened the first time it is needed (a face quad-meshed, a mesh read
// back) rather than linked, so that a run of hexpen that needs no Gmsh does not load it: linked,
// its library and the ninety it pulls in (MPI, HDF5, FLTK...) took about 0.09 s of every start.
//
// Gmsh keeps one global state. Everything that calls it holds this lock, and the first caller
// opens and initialises it (quiet, one thread); a library that cannot be opened is a ModelError.
#include <cstddef>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace hexpen::core {

std::unique_lock<std::mutex> lock_gmsh();

// After Gmsh failed to read a file: a fresh Gmsh (with the lock held), since the failed read
// leaves state behind that makes the next surface mesh come out empty.
void restart_gmsh(const std::unique_lock<std::mutex>& lock);

// The part of Gmsh's C++ API (gmsh.h) that core uses, with its names, arguments and defaults,
// called through Gmsh's C API (gmshc.h). Where Gmsh reports an error, each throws
// std::runtime_error with Gmsh's last error message. Call them with lock_gmsh() held.
namespace gmsh_api {

using vectorpair = std::vector<std::pair<int, int>>;

void clear();
void open(const std::string& file);
namespace logger {
void getLastError(std::string& error);
}
namespace option {
void setNumber(const std::string& name, double value);
}
namespace model {
void add(const std::string& name);
void getEntities(vectorpair& dimTags, int dim = -1);
void getParametrizationBounds(int dim, int tag, std::vector<double>& min, std::vector<double>& max);
void getValue(int dim, int tag, const std::vector<double>& parametricCoord, std::vector<double>& coord);
namespace mesh {
void clear(const vectorpair& dimTags = vectorpair());
void generate(int dim = 3);
void getElements(std::vector<int>& elementTypes, std::vector<std::vector<std::size_t>>& elementTags,
                 std::vector<std::vector<std::size_t>>& nodeTags, int dim = -1, int tag = -1);
void getElementsByType(int elementType, std::vector<std::size_t>& elementTags, std::vector<std::size_t>& nodeTags,
                       int tag = -1);
void getNodes(std::vector<std::size_t>& nodeTags, std::vector<double>& coord, std::vector<double>& parametricCoord,
              int dim = -1, int tag = -1, bool includeBoundary = false, bool returnParametricCoord = true);
void setTransfiniteCurve(int tag, int numNodes);
}  // namespace mesh
namespace occ {
void importShapesNativePointer(const void* shape, vectorpair& outDimTags, bool highestDimOnly = true);
void synchronize();
}  // namespace occ
}  // namespace model

}  // namespace gmsh_api
}  // namespace hexpen::core
