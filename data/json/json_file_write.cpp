#include "data/json/json_file_write.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "data/error.h"
#include "data/file_replace.h"

namespace easel {

namespace {
namespace fs = std::filesystem;

void checkReplaceable(const fs::path& path, const std::string& kind) {
  std::error_code ec;
  const auto status = fs::status(path, ec);
  if (!fs::exists(status)) return;
  if (!fs::is_regular_file(status))
    throw InputError(path.string(), "refusing to overwrite: not a regular file");
  const std::string notScene = "refusing to overwrite: the file is not an Easel " + kind +
                               " (no JSON object with a \"version\" key)";
  if (fs::file_size(path, ec) > (16u << 20)) throw InputError(path.string(), notScene);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream content;
  content << in.rdbuf();
  const nlohmann::json old = nlohmann::json::parse(content.str(), nullptr, false);
  if (old.is_discarded() || !old.is_object() || !old.contains("version"))
    throw InputError(path.string(), notScene);
}
}  // namespace

void replaceJsonFile(const std::filesystem::path& path, const std::string& kind,
                     const std::function<std::string()>& makeContent) {
  checkReplaceable(path, kind);
  const std::string content = makeContent();
  const std::error_code ec = replaceFile(path, "", [&](const fs::path& temp) {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    if (!out)
      throw InputError(path.string(), "cannot write " + kind + " (temporary file " + temp.string() +
                                          " cannot be created)");
    out << content;
    out.flush();
    if (!out) throw InputError(path.string(), "cannot write " + kind + " (write failed; disk full?)");
  });
  if (ec) throw InputError(path.string(), "cannot replace " + kind + " file: " + ec.message());
}


}  // namespace easel
