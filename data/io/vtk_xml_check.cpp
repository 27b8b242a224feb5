#include "data/io/vtk_xml_check.h"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <optional>
#include <string>
#include <string_view>

#include "data/error.h"
#include "data/io/file_checks.h"
#include "data/io/header_text.h"

namespace easel::io {

namespace {

namespace fs = std::filesystem;

// The XML part read into memory: ASCII volumes beyond it are rare enough to go unchecked.
constexpr std::size_t kMaxXmlBytes = std::size_t{256} << 20;

std::optional<std::string> attribute(std::string_view tag, std::string_view name) {
  for (std::size_t pos = tag.find(name); pos != std::string_view::npos;
       pos = tag.find(name, pos + 1)) {
    const std::size_t after = pos + name.size();
    if (pos == 0 || !std::isspace(static_cast<unsigned char>(tag[pos - 1]))) continue;
    if (after + 1 >= tag.size() || tag[after] != '=' || tag[after + 1] != '"') continue;
    const std::size_t end = tag.find('"', after + 2);
    if (end == std::string_view::npos) return std::nullopt;
    return std::string(tag.substr(after + 2, end - after - 2));
  }
  return std::nullopt;
}

int valueSize(const std::string& type) {
  if (type == "Int8" || type == "UInt8" || type == "Char") return 1;
  if (type == "Int16" || type == "UInt16") return 2;
  if (type == "Int32" || type == "UInt32" || type == "Float32") return 4;
  if (type == "Int64" || type == "UInt64" || type == "Float64" || type == "IdType") return 8;
  return 0;
}

// Reads the header words of appended blocks.
class AppendedData {
 public:
  AppendedData(const fs::path& path, std::uint64_t begin, std::uint64_t end, int wordSize,
               bool bigEndian)
      : in_(path, std::ios::binary),
        begin_(begin),
        end_(end),
        wordSize_(wordSize),
        big_(bigEndian) {}
  std::uint64_t begin() const { return begin_; }
  std::uint64_t end() const { return end_; }
  int wordSize() const { return wordSize_; }
  // The word at absolute file offset `at`, or nullopt when it does not fit before end().
  std::optional<std::uint64_t> word(std::uint64_t at) {
    if (at < begin_ || at + std::uint64_t(wordSize_) > end_) return std::nullopt;
    unsigned char b[8] = {};
    in_.seekg(std::streamoff(at));
    if (!in_.read(reinterpret_cast<char*>(b), wordSize_)) return std::nullopt;
    std::uint64_t v = 0;
    for (int i = 0; i < wordSize_; ++i) {
      const int byte = big_ ? i : wordSize_ - 1 - i;
      v = (v << 8) | b[byte];
    }
    return v;
  }

 private:
  std::ifstream in_;
  std::uint64_t begin_, end_;
  int wordSize_;
  bool big_;
};

// Numbers in an ASCII array's text; nullopt (with the bad token) when one is not a number.
std::optional<std::uint64_t> countNumbers(std::string_view text, std::string& bad) {
  std::uint64_t n = 0;
  std::size_t i = 0;
  while (i < text.size()) {
    while (i < text.size() && std::isspace(static_cast<unsigned char>(text[i]))) ++i;
    if (i >= text.size()) break;
    std::size_t j = i;
    while (j < text.size() && !std::isspace(static_cast<unsigned char>(text[j]))) ++j;
    const std::string token(text.substr(i, j - i));
    double value = 0.0;
    if (!parseDouble(token, value)) {
      bad = token.substr(0, 40);
      return std::nullopt;
    }
    ++n;
    i = j;
  }
  return n;
}

}  // namespace

void validateVtkXml(const fs::path& path, VtkXmlKind kind) {
  auto fail = [&](const std::string& m) -> void {
    throw InputError(path.string(), "VTK XML: " + m);
  };
  std::error_code ec;
  const std::uint64_t fileSize = fs::file_size(path, ec);
  if (ec) fail("cannot read the file size: " + ec.message());
  // The file's last bytes: its closing tag, and </AppendedData> before it.
  const std::uint64_t tailSize = std::min<std::uint64_t>(fileSize, 4096);
  std::string lastBytes(std::size_t(tailSize), '\0');
  {
    std::ifstream in(path, std::ios::binary);
    in.seekg(std::streamoff(fileSize - tailSize));
    in.read(lastBytes.data(), std::streamsize(tailSize));
  }
  // VTK's reader silently accepts appended data cut short: a file without its closing tag (in
  // the last 256 bytes, trailing white space aside) is refused as truncated.
  std::string closing =
      lastBytes.substr(lastBytes.size() - std::min<std::size_t>(lastBytes.size(), 256));
  while (!closing.empty() && std::isspace(static_cast<unsigned char>(closing.back())))
    closing.pop_back();
  if (!closing.ends_with("</VTKFile>"))
    throw InputError(path.string(), "VTK XML file does not end with </VTKFile> (truncated?)");
  // Appended files keep their XML in the first bytes; only inline data needs the long read.
  std::string prefix = readFilePrefix(path, std::size_t{1} << 20);
  std::size_t appendedTag = prefix.find("<AppendedData");
  if (appendedTag == std::string::npos && fileSize > prefix.size()) {
    prefix = readFilePrefix(path, kMaxXmlBytes);
    appendedTag = prefix.find("<AppendedData");
  }
  const std::string_view xml = std::string_view(prefix).substr(
      0, appendedTag == std::string::npos ? prefix.size() : appendedTag);
  if (appendedTag == std::string::npos && fileSize > prefix.size()) return;  // beyond kMaxXmlBytes

  const std::size_t fileTagAt = xml.find("<VTKFile");
  if (fileTagAt == std::string_view::npos) fail("no <VTKFile> element");
  const std::string_view fileTag = xml.substr(fileTagAt, xml.find('>', fileTagAt) - fileTagAt);
  const std::string headerType = attribute(fileTag, "header_type").value_or("UInt32");
  if (headerType != "UInt32" && headerType != "UInt64")
    fail("header_type '" + headerType + "' is not UInt32 or UInt64");
  const std::string byteOrder = attribute(fileTag, "byte_order").value_or("LittleEndian");
  if (byteOrder != "LittleEndian" && byteOrder != "BigEndian")
    fail("byte_order '" + byteOrder + "' is not LittleEndian or BigEndian");
  const std::string compressor = attribute(fileTag, "compressor").value_or("");
  if (!compressor.empty() && compressor != "vtkZLibDataCompressor" &&
      compressor != "vtkLZ4DataCompressor" && compressor != "vtkLZMADataCompressor")
    fail("compressor '" + compressor + "' is not one VTK writes");

  // Points of the (single) piece: the length of every point array.
  std::optional<std::uint64_t> points;
  const std::size_t pieceAt = xml.find("<Piece");
  if (pieceAt != std::string_view::npos &&
      xml.find("<Piece", pieceAt + 1) == std::string_view::npos) {
    const std::string_view pieceTag = xml.substr(pieceAt, xml.find('>', pieceAt) - pieceAt);
    if (kind == VtkXmlKind::ImageData) {
      if (const auto extent = attribute(pieceTag, "Extent")) {
        long long e[6];
        char tail = 0;
        if (std::sscanf(extent->c_str(), "%lld %lld %lld %lld %lld %lld %c", &e[0], &e[1], &e[2],
                        &e[3], &e[4], &e[5], &tail) == 6 &&
            e[1] >= e[0] && e[3] >= e[2] && e[5] >= e[4] && e[1] - e[0] < (1 << 24) &&
            e[3] - e[2] < (1 << 24) && e[5] - e[4] < (1 << 24))
          points = std::uint64_t(e[1] - e[0] + 1) * std::uint64_t(e[3] - e[2] + 1) *
                   std::uint64_t(e[5] - e[4] + 1);
      }
    } else if (const auto n = attribute(pieceTag, "NumberOfPoints")) {
      points = parseCount(*n);
    }
  }

  std::optional<AppendedData> appended;
  if (appendedTag != std::string::npos) {
    const std::size_t tagEnd = prefix.find('>', appendedTag);
    if (tagEnd == std::string::npos) fail("<AppendedData> is not closed");
    const std::string encoding =
        attribute(std::string_view(prefix).substr(appendedTag, tagEnd - appendedTag), "encoding")
            .value_or("");
    std::size_t underscore = tagEnd + 1;
    while (underscore < prefix.size() &&
           std::isspace(static_cast<unsigned char>(prefix[underscore])))
      ++underscore;
    if (underscore >= prefix.size() || prefix[underscore] != '_')
      fail("<AppendedData> does not start with '_'");
    const std::size_t close = lastBytes.rfind("</AppendedData>");
    if (close == std::string::npos) fail("no </AppendedData> at the end of the file");
    const std::uint64_t end = fileSize - tailSize + close;
    if (end < underscore + 1) fail("</AppendedData> comes before its data");
    // base64 appended data has its own length framing, decoded by VTK with bounds checks.
    if (encoding == "raw")
      appended.emplace(path, underscore + 1, end, headerType == "UInt64" ? 8 : 4,
                       byteOrder == "BigEndian");
  }

  // Walk the elements in order, tracking the section each DataArray belongs to.
  std::string section;
  for (std::size_t at = xml.find('<'); at != std::string_view::npos; at = xml.find('<', at + 1)) {
    const std::size_t tagEnd = xml.find('>', at);
    if (tagEnd == std::string_view::npos) fail("an element is not closed");
    const std::string_view tag = xml.substr(at, tagEnd - at);
    auto opens = [&](std::string_view name) {
      return tag.substr(1, name.size()) == name &&
             (tag.size() == name.size() + 1 ||
              std::isspace(static_cast<unsigned char>(tag[name.size() + 1])));
    };
    if (tag.rfind("</", 0) == 0) {
      if (tag.substr(2) == section) section.clear();
      continue;
    }
    for (std::string_view s :
         {"PointData", "Points", "CellData", "Polys", "Lines", "Verts", "Strips", "FieldData"})
      if (opens(s)) section = std::string(s);
    if (!opens("DataArray")) continue;

    const std::string name = attribute(tag, "Name").value_or("(unnamed)");
    const std::string what = "DataArray '" + name + "'";
    const std::string type = attribute(tag, "type").value_or("");
    // String and bit arrays (field data, labels) have no fixed value size: VTK checks them.
    if (type == "String" || type == "Bit") continue;
    const int size = valueSize(type);
    if (size == 0) fail(what + " has type '" + type + "', not one VTK writes");
    const auto components = parseCount(attribute(tag, "NumberOfComponents").value_or("1"));
    if (!components || *components == 0 || *components > 4096)
      fail(what + " has NumberOfComponents '" + attribute(tag, "NumberOfComponents").value_or("") +
           "'");
    // vtkXMLPolyDataReader leaks the array it read when the points are not 3-vectors (an
    // attribute name damaged, found by the sanitized fault-injection test); refuse it first.
    if (section == "Points" && *components != 3)
      fail(what + " holds the points with NumberOfComponents " + std::to_string(*components) +
           " (missing or damaged attribute?); points have 3");
    std::optional<std::uint64_t> expected;
    if (points && (section == "PointData" || section == "Points")) expected = *points * *components;
    const std::string format = attribute(tag, "format").value_or("");

    if (format == "ascii") {
      const bool empty = tag.back() == '/';
      const std::size_t close = empty ? tagEnd : xml.find("</DataArray>", tagEnd);
      if (close == std::string_view::npos) fail(what + " is not closed");
      std::string bad;
      const auto count = empty ? std::optional<std::uint64_t>(0)
                               : countNumbers(xml.substr(tagEnd + 1, close - tagEnd - 1), bad);
      if (!count) fail(what + " holds '" + bad + "', which is not a number");
      if (expected && *count != *expected)
        fail(what + " holds " + std::to_string(*count) + " numbers where its " + section +
             " needs " + std::to_string(*expected) + " (damaged text?)");
    } else if (format == "appended" && appended) {
      const auto offset = parseCount(attribute(tag, "offset").value_or(""));
      if (!offset) fail(what + " has no valid offset");
      const std::uint64_t h = std::uint64_t(appended->wordSize());
      const std::uint64_t start = appended->begin() + *offset;
      auto past = [&](const std::string& part) {
        fail(what + ": " + part + " at offset " + std::to_string(*offset) +
             " runs past the end of the " + std::to_string(appended->end() - appended->begin()) +
             " bytes of appended data");
      };
      std::uint64_t bytes = 0;
      if (compressor.empty()) {
        const auto n = appended->word(start);
        if (!n) past("the byte count");
        if (*n > appended->end() - start - h) past("its " + std::to_string(*n) + " bytes");
        bytes = *n;
      } else {
        const auto blocks = appended->word(start), blockSize = appended->word(start + h),
                   lastSize = appended->word(start + 2 * h);
        if (!blocks || !blockSize || !lastSize) past("the compression header");
        if (*blocks > (appended->end() - start) / h)
          past("a header of " + std::to_string(*blocks) + " blocks");
        if (*blocks > 0 && (*blockSize == 0 || *lastSize > *blockSize))
          fail(what + ": compression header with block size " + std::to_string(*blockSize) +
               " and last block size " + std::to_string(*lastSize) + " is inconsistent");
        std::uint64_t compressed = 0;
        for (std::uint64_t b = 0; b < *blocks; ++b) {
          const auto c = appended->word(start + (3 + b) * h);
          if (!c) past("the compressed block sizes");
          compressed += *c;
        }
        if (compressed > appended->end() - start - (3 + *blocks) * h)
          past("its " + std::to_string(compressed) + " compressed bytes");
        bytes = *blocks == 0
                    ? 0
                    : (*blocks - 1) * *blockSize + (*lastSize == 0 ? *blockSize : *lastSize);
      }
      if (expected && bytes != *expected * std::uint64_t(size))
        fail(what + " holds " + std::to_string(bytes) + " bytes where its " + section + " needs " +
             std::to_string(*expected) + " x " + std::to_string(size) + " bytes");
    }
  }
}

}  // namespace easel::io
