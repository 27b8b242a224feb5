#pragma once
// Checks every reader makes before a third-party parser sees a file, so that a missing, empty,
// unreadable or mistyped path is reported by name instead of as a parser's confusion.
#include <cstdint>
#include <filesystem>
#include <string>

namespace easel::io {

// Throws InputError unless `path` is a non-empty regular file this process can open.
// `what` names the expected kind ("NIfTI file") for the message. Returns the file size.
std::uintmax_t requireReadableFile(const std::filesystem::path& path, const std::string& what);

// Lower-case extension, with ".gz" kept together with the one before it (".nii.gz").
std::string lowerExtension(const std::filesystem::path& path);

// Up to `maxBytes` from the start of the file (for text headers).
std::string readFilePrefix(const std::filesystem::path& path, std::size_t maxBytes);

}  // namespace easel::io
