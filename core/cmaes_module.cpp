#include "cmaes_module.hpp"

#ifdef ORTHOGAIT_HAVE_PAGMO
#include <dlfcn.h>
#include <unistd.h>

#include <array>
#endif

namespace og {
namespace {

#ifdef ORTHOGAIT_HAVE_PAGMO
constexpr const char* kModuleFile = "libog_cmaes.so";

std::string executable_folder() {
  std::array<char, 4096> path{};
  const ssize_t n = readlink("/proc/self/exe", path.data(), path.size() - 1);
  const std::string exe(path.data(), n > 0 ? static_cast<std::size_t>(n) : 0);
  const auto slash = exe.rfind('/');
  return slash == std::string::npos ? "." : exe.substr(0, slash);
}

CmaesModule load() {
  const std::string folder = executable_folder();
  std::string errors;
  for (const std::string& path :
       {folder + "/" + kModuleFile, folder + "/../lib/orthogait/" + kModuleFile}) {
    void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    void* entry = handle ? dlsym(handle, "og_cmaes_box_search") : nullptr;
    if (entry) return {reinterpret_cast<og_cmaes_box_search_fn>(entry), ""};
    const std::string error = dlerror();  // names the path where the module itself is missing
    errors +=
        (errors.empty() ? "" : "; ") + (error.rfind(path, 0) == 0 ? error : path + ": " + error);
    if (handle) dlclose(handle);
  }
  return {nullptr, "this build's pagmo module did not load (" + errors + ")"};
}
#else
CmaesModule load() {
  return {nullptr, "this build has no pagmo (install libpagmo-dev and rebuild)"};
}
#endif

}  // namespace

const CmaesModule& cmaes_module() {
  static const CmaesModule module = load();  // once, thread-safe (a function's static)
  return module;
}

}  // namespace og
