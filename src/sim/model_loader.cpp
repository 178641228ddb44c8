#include "sim/model_loader.h"

#include <cstring>
#include <fstream>
#include <sstream>

#include "core/error.h"
#include "core/file.h"

namespace htamp::sim {
namespace {

// mjVFS holds fixed arrays of 2000 names of 1000 bytes: too large for the stack, so it lives on the heap and
// its file buffers are released by mj_deleteVFS when this owner goes away.
class VirtualFiles {
 public:
  VirtualFiles() : vfs_(std::make_unique<mjVFS>()) { mj_defaultVFS(vfs_.get()); }
  ~VirtualFiles() { mj_deleteVFS(vfs_.get()); }
  VirtualFiles(const VirtualFiles&) = delete;
  VirtualFiles& operator=(const VirtualFiles&) = delete;

  void add(const MjcfFile& file) {
    if (file.name.empty() || file.name.size() >= mjMAXVFSNAME)
      throw InputError("MJCF file name '" + file.name + "' is empty or too long for MuJoCo's VFS");
    int rc = mj_makeEmptyFileVFS(vfs_.get(), file.name.c_str(), static_cast<int>(file.contents.size()));
    if (rc == 2) throw InputError("MJCF file name '" + file.name + "' given twice");
    if (rc != 0) throw InputError("MuJoCo's VFS is full");
    int index = mj_findFileVFS(vfs_.get(), file.name.c_str());
    std::memcpy(vfs_->filedata[index], file.contents.data(), file.contents.size());
  }
  const mjVFS* get() const { return vfs_.get(); }

 private:
  std::unique_ptr<mjVFS> vfs_;
};

}  // namespace

ModelPtr compile_mjcf(const MjcfFile& main, const std::vector<MjcfFile>& includes, const std::string& source_name) {
  VirtualFiles vfs;
  vfs.add(main);
  for (const MjcfFile& f : includes) vfs.add(f);
  char error[1024] = "";
  mjModel* m = mj_loadXML(main.name.c_str(), vfs.get(), error, sizeof(error));
  if (!m) {
    throw InputError(SourceLocation{source_name.empty() ? main.name : source_name, 0, 0},
                     std::string("MuJoCo cannot compile the model: ") + error);
  }
  return ModelPtr(m);
}

std::string read_text_file(const std::string& path) { return htamp::read_text_file(path); }

}  // namespace htamp::sim
