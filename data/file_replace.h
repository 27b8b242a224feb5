#pragma once
// Writing a file so that an existing one is either replaced whole or left as it was: the content
// goes to a temporary name beside the target (one file system, so the rename is atomic), is
// flushed to disk (else a crash soon after the rename could leave the name pointing at data that
// never reached it), and is renamed over the target. The one mechanism behind every file Easel
// writes: images, JSON documents, volumes, caches.
#include <filesystem>
#include <functional>
#include <string>
#include <system_error>

namespace easel {

// Calls write(temp) for a fresh temporary path beside `path` (hidden, unique per process and
// call, ending in `suffix`, which must end `path`'s name: writers that pick their format by the
// name's extension need it), then renames it over `path`. If write throws, the temporary file is
// removed and the exception passed on. Returns the rename's error, the temporary file removed,
// or an empty code; the caller words the message.
[[nodiscard]] std::error_code replaceFile(
    const std::filesystem::path& path, const std::string& suffix,
    const std::function<void(const std::filesystem::path&)>& write);

}  // namespace easel
