// A strict PLY reader: ASCII and binary (both byte orders); no PLY library is packaged for C++
// in Debian. Counts are checked against the file size before anything is allocated.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "scenes/geometry.hpp"
#include "scenes/loaders.hpp"

namespace oit {
namespace {

enum class Format { kAscii, kLittle, kBig };

struct Property {
  std::string name;
  std::string type;        // scalar type, or the item type of a list
  std::string count_type;  // non-empty for lists
};
struct Element {
  std::string name;
  uint64_t count = 0;
  std::vector<Property> properties;
};

int type_size(const std::string& t) {
  if (t == "char" || t == "uchar" || t == "int8" || t == "uint8") return 1;
  if (t == "short" || t == "ushort" || t == "int16" || t == "uint16") return 2;
  if (t == "int" || t == "uint" || t == "float" || t == "int32" || t == "uint32" || t == "float32")
    return 4;
  if (t == "double" || t == "float64") return 8;
  return 0;
}

class Reader {
 public:
  Reader(const std::string& file, std::string data, size_t pos, Format f)
      : file_(file), data_(std::move(data)), pos_(pos), format_(f) {}

  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(fmt::format("{}: {}", file_, what));
  }

  // A list's length, checked before it sizes a loop: a whole number of at most kMaxList items
  // (a cast of 1e30 or -1 to int is undefined, and a huge count would spin on a tiny file).
  int list_count(double n, const std::string& element, uint64_t k, const std::string& property) {
    constexpr double kMaxList = 1 << 16;
    if (!(n >= 0 && n <= kMaxList) || n != std::floor(n))
      fail(fmt::format("{} {} has a list '{}' of {} items (at most {})", element, k, property, n,
                       kMaxList));
    return int(n);
  }

  double scalar(const std::string& type) {
    if (format_ == Format::kAscii) return ascii_number();
    const int size = type_size(type);
    if (pos_ + size > data_.size()) fail("file ends inside the data (truncated?)");
    unsigned char b[8];
    std::memcpy(b, data_.data() + pos_, size);
    pos_ += size;
    if ((format_ == Format::kBig) != (std::endian::native == std::endian::big))
      std::reverse(b, b + size);
    auto as = [&]<class T>(T) {
      T v;
      std::memcpy(&v, b, sizeof(T));
      return double(v);
    };
    if (type == "char" || type == "int8") return as(int8_t{});
    if (type == "uchar" || type == "uint8") return as(uint8_t{});
    if (type == "short" || type == "int16") return as(int16_t{});
    if (type == "ushort" || type == "uint16") return as(uint16_t{});
    if (type == "int" || type == "int32") return as(int32_t{});
    if (type == "uint" || type == "uint32") return as(uint32_t{});
    if (type == "float" || type == "float32") return as(float{});
    return as(double{});
  }

 private:
  double ascii_number() {
    while (pos_ < data_.size() && std::isspace(static_cast<unsigned char>(data_[pos_]))) ++pos_;
    if (pos_ >= data_.size()) fail("file ends inside the data (truncated?)");
    double v = 0;
    const char* begin = data_.data() + pos_;
    auto [end, ec] = std::from_chars(begin, data_.data() + data_.size(), v);
    if (ec == std::errc::result_out_of_range) {
      v = std::numeric_limits<double>::infinity();
    } else if (ec != std::errc()) {
      // from_chars rejects "nan"/"inf" spellings like "-nan"; read them so validation can say so.
      if (std::strncmp(begin, "nan", 3) == 0 || std::strncmp(begin, "-nan", 4) == 0) {
        v = std::nan("");
        end = begin + (begin[0] == '-' ? 4 : 3);
      } else {
        fail(fmt::format("expected a number at byte {}", pos_));
      }
    }
    pos_ = size_t(end - data_.data());
    return v;
  }

  std::string file_;
  std::string data_;
  size_t pos_;
  Format format_;
};

}  // namespace

Mesh read_ply_mesh(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(fmt::format("{}: cannot open file", file));
  std::string data((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto fail = [&](const std::string& what) -> void {
    throw std::runtime_error(fmt::format("{}: {}", file, what));
  };
  if (data.rfind("ply", 0) != 0) fail("not a PLY file (no 'ply' magic)");
  const size_t header_end = data.find("end_header");
  if (header_end == std::string::npos) fail("no end_header (truncated header?)");
  size_t body = data.find('\n', header_end);
  if (body == std::string::npos) fail("nothing after end_header");
  ++body;

  std::istringstream header(data.substr(0, header_end));
  std::string line;
  std::optional<Format> format;
  std::vector<Element> elements;
  while (std::getline(header, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::istringstream words(line);
    std::string key;
    words >> key;
    if (key == "format") {
      std::string f;
      words >> f;
      if (f == "ascii")
        format = Format::kAscii;
      else if (f == "binary_little_endian")
        format = Format::kLittle;
      else if (f == "binary_big_endian")
        format = Format::kBig;
      else
        fail(fmt::format("unknown format '{}'", f));
    } else if (key == "element") {
      Element e;
      std::string count;
      words >> e.name >> count;
      auto [p, ec] = std::from_chars(count.data(), count.data() + count.size(), e.count);
      if (ec != std::errc() || p != count.data() + count.size())
        fail(fmt::format("element '{}' has a bad count '{}'", e.name, count));
      elements.push_back(std::move(e));
    } else if (key == "property") {
      if (elements.empty()) fail("property before any element");
      Property p;
      std::string type;
      words >> type;
      if (type == "list")
        words >> p.count_type >> p.type >> p.name;
      else
        p.type = type, words >> p.name;
      if (type_size(p.type) == 0 || (!p.count_type.empty() && type_size(p.count_type) == 0))
        fail(fmt::format("property '{}' has an unknown type", p.name));
      elements.back().properties.push_back(std::move(p));
    }
  }
  if (!format) fail("no format line");

  // Sizes before allocation: every item takes at least one byte per property (ASCII: a digit
  // and a separator), so a count the file cannot hold is refused here, not by the allocator.
  const uint64_t bytes = data.size() - body;
  for (const Element& e : elements) {
    const uint64_t min_item =
        std::max<uint64_t>(1, e.properties.size()) * (*format == Format::kAscii ? 2 : 1);
    if (e.count > bytes / min_item + 1)
      fail(fmt::format("element '{}' declares {} items but the data has only {} bytes", e.name,
                       e.count, bytes));
  }

  Reader r(file, std::move(data), body, *format);
  Mesh mesh{.name = path.filename().string()};
  bool have_vertices = false, have_faces = false;
  for (const Element& e : elements) {
    if (e.name == "vertex") {
      int xi = -1, yi = -1, zi = -1;
      for (int i = 0; i < int(e.properties.size()); ++i) {
        const auto& n = e.properties[i].name;
        if (!e.properties[i].count_type.empty()) continue;
        if (n == "x") xi = i;
        if (n == "y") yi = i;
        if (n == "z") zi = i;
      }
      if (xi < 0 || yi < 0 || zi < 0) fail("vertex element lacks x, y or z");
      mesh.vertices.resize(e.count);
      double v[3] = {0, 0, 0};
      for (uint64_t k = 0; k < e.count; ++k) {
        for (int i = 0; i < int(e.properties.size()); ++i) {
          const Property& p = e.properties[i];
          if (!p.count_type.empty()) {
            const int n = r.list_count(r.scalar(p.count_type), e.name, k, p.name);
            for (int j = 0; j < n; ++j) r.scalar(p.type);
            continue;
          }
          const double x = r.scalar(p.type);
          if (i == xi) v[0] = x;
          if (i == yi) v[1] = x;
          if (i == zi) v[2] = x;
        }
        mesh.vertices[k].position = {float(v[0]), float(v[1]), float(v[2])};
        if (!std::isfinite(mesh.vertices[k].position.x) ||
            !std::isfinite(mesh.vertices[k].position.y) ||
            !std::isfinite(mesh.vertices[k].position.z))
          fail(fmt::format("vertex {} has a non-finite position", k));
      }
      have_vertices = true;
    } else if (e.name == "face") {
      for (uint64_t k = 0; k < e.count; ++k)
        for (const Property& p : e.properties) {
          if (p.count_type.empty()) {
            r.scalar(p.type);
            continue;
          }
          const double n = r.scalar(p.count_type);
          if (!(n >= 0 && n <= 1024) || n != std::floor(n))
            fail(fmt::format("face {} has {} vertices", k, n));
          const bool indices = p.name == "vertex_indices" || p.name == "vertex_index";
          std::vector<uint32_t> poly;
          for (int j = 0; j < int(n); ++j) {
            const double idx = r.scalar(p.type);
            if (!indices) continue;
            if (!(idx >= 0 && idx < double(mesh.vertices.size())))
              fail(fmt::format("face {} uses vertex {} of {}", k, idx, mesh.vertices.size()));
            // An ASCII file can spell any number; an index that is not whole is not one.
            if (idx != std::floor(idx))
              fail(fmt::format("face {} has vertex index {}, not a whole number", k, idx));
            poly.push_back(uint32_t(idx));
          }
          if (!indices) continue;
          if (poly.size() < 3) fail(fmt::format("face {} has fewer than 3 vertices", k));
          for (size_t j = 1; j + 1 < poly.size(); ++j)
            mesh.indices.insert(mesh.indices.end(), {poly[0], poly[j], poly[j + 1]});
          have_faces = true;
        }
    } else {
      for (uint64_t k = 0; k < e.count; ++k)
        for (const Property& p : e.properties) {
          const int n =
              p.count_type.empty() ? 1 : r.list_count(r.scalar(p.count_type), e.name, k, p.name);
          for (int j = 0; j < n; ++j) r.scalar(p.type);
        }
    }
  }
  if (!have_vertices) fail("no vertex element");
  if (!have_faces) fail("no faces");
  compute_smooth_normals(mesh);
  return mesh;
}

}  // namespace oit
