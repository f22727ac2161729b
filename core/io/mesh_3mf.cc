#include "io/mesh_3mf.h"

#include <lib3mf/Model/COM/NMR_DLLInterfaces.h>

#include <cstdio>
#include <filesystem>
#include <mutex>

#include "io/json_util.h"

namespace cogform {
namespace {

using namespace NMR;

// Releases a lib3mf handle when it goes out of scope.
struct Handle {
  PLib3MFBase* p = nullptr;
  ~Handle() {
    if (p) lib3mf_release(p);
  }
};

// lib3mf 1.8 does not say it may be called from two threads at once: its calls take turns (the
// export runs them beside the grids and pictures, which do not need it).
std::mutex& Lib3mfMutex() {
  static std::mutex m;
  return m;
}

std::string LastError(PLib3MFBase* instance, const std::string& what) {
  DWORD code = 0;
  LPCSTR message = nullptr;
  if (instance) lib3mf_getlasterror(instance, &code, &message);
  return what + (message ? std::string(" (") + message + ")" : "");
}

}  // namespace

namespace {

// A mesh object of the model with the mesh's geometry; "" or what went wrong.
std::string AddMeshObject(PLib3MFModel* model, const std::string& name, const Mesh& m, Handle* object) {
  if (lib3mf_model_addmeshobject(model, &object->p) != LIB3MF_OK) return LastError(model, "cannot add an object");
  lib3mf_object_setnameutf8(object->p, name.c_str());
  std::vector<MODELMESHVERTEX> vertices(m.vertices.size());
  for (size_t i = 0; i < vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) vertices[i].m_fPosition[k] = static_cast<FLOAT>(m.vertices[i][k]);
  std::vector<MODELMESHTRIANGLE> triangles(m.triangles.size());
  for (size_t i = 0; i < triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) triangles[i].m_nIndices[k] = static_cast<DWORD>(m.triangles[i][k]);
  if (lib3mf_meshobject_setgeometry(object->p, vertices.data(), static_cast<DWORD>(vertices.size()), triangles.data(),
                                    static_cast<DWORD>(triangles.size())) != LIB3MF_OK)
    return LastError(object->p, "cannot set the mesh of '" + name + "'");
  return "";
}

}  // namespace

Status Write3mf(const std::vector<Named3mfObject>& objects, const std::string& path) {
  std::lock_guard<std::mutex> lock(Lib3mfMutex());
  Handle model;
  if (lib3mf_createmodel(&model.p) != LIB3MF_OK) return MakeError(path + ": lib3mf could not create a model");
  lib3mf_model_setunit(model.p, MODELUNIT_MILLIMETER);
  for (const auto& o : objects) {
    Handle mesh;
    std::string error = AddMeshObject(model.p, o.name, *o.mesh, &mesh);
    if (!error.empty()) return MakeError(path + ": " + error);
    Handle item;
    if (lib3mf_model_addbuilditem(model.p, mesh.p, nullptr, &item.p) != LIB3MF_OK)
      return MakeError(LastError(model.p, path + ": cannot add the build item of '" + o.name + "'"));
  }
  Handle writer;
  if (lib3mf_model_querywriter(model.p, "3mf", &writer.p) != LIB3MF_OK) return MakeError(path + ": lib3mf has no 3MF writer");
  std::string tmp = TempSiblingPath(path);
  if (lib3mf_writer_writetofileutf8(writer.p, tmp.c_str()) != LIB3MF_OK) {
    std::remove(tmp.c_str());
    return MakeError(LastError(writer.p, path + ": cannot write the 3MF file"));
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) return MakeError(path + ": cannot move the 3MF file into place (" + ec.message() + ")");
  return Ok{};
}

Result<std::vector<Read3mfObject>> Read3mf(const std::string& path) {
  std::lock_guard<std::mutex> lock(Lib3mfMutex());
  Handle model;
  if (lib3mf_createmodel(&model.p) != LIB3MF_OK) return MakeError(path + ": lib3mf could not create a model");
  Handle reader;
  if (lib3mf_model_queryreader(model.p, "3mf", &reader.p) != LIB3MF_OK) return MakeError(path + ": lib3mf has no 3MF reader");
  if (lib3mf_reader_readfromfileutf8(reader.p, path.c_str()) != LIB3MF_OK)
    return MakeError(LastError(reader.p, path + ": cannot read the 3MF file"));
  Handle it;
  if (lib3mf_model_getmeshobjects(model.p, &it.p) != LIB3MF_OK) return MakeError(path + ": cannot list the objects");
  std::vector<Read3mfObject> out;
  BOOL more = false;
  while (lib3mf_resourceiterator_movenext(it.p, &more) == LIB3MF_OK && more) {
    Handle res;
    if (lib3mf_resourceiterator_getcurrent(it.p, &res.p) != LIB3MF_OK) break;
    Read3mfObject o;
    ULONG needed = 0;
    lib3mf_object_getnameutf8(res.p, nullptr, 0, &needed);
    std::string name(needed + 1, '\0');
    lib3mf_object_getnameutf8(res.p, &name[0], needed + 1, &needed);
    name.resize(needed);
    o.name = name;
    DWORD t = 0, v = 0;
    lib3mf_meshobject_gettrianglecount(res.p, &t);
    lib3mf_meshobject_getvertexcount(res.p, &v);
    o.triangles = static_cast<int>(t), o.vertices = static_cast<int>(v);
    BOOL manifold = false;
    lib3mf_meshobject_ismanifoldandoriented(res.p, &manifold);
    o.manifold_and_oriented = manifold;
    out.push_back(o);
  }
  return out;
}

}  // namespace cogform
