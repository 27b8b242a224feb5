#pragma once
// Saving Easel's JSON documents without ever losing the file they replace.
#include <filesystem>
#include <functional>
#include <string>

namespace easel {

// Writes `content()` to a temporary file beside `path` and renames it over `path`, so a crash
// never leaves a half-written file. Refuses (InputError) to replace an existing file that is
// not an Easel JSON document (a JSON object with a "version" key), or not a regular file;
// `kind` ("scene") names the document in messages. `content` runs after that check.
void replaceJsonFile(const std::filesystem::path& path, const std::string& kind,
                     const std::function<std::string()>& content);

}  // namespace easel
