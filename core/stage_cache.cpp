#include "core/stage_cache.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

namespace inkflow {

namespace fs = std::filesystem;

namespace {
constexpr std::uint64_t kPrime = 1099511628211ull;
constexpr std::uint32_t kMagic = 0x31464B49;  // "IKF1"
}  // namespace

CacheKey::CacheKey(const std::string& stage) : stage_(stage) {
  add(stage);
  // The OpenCV the stages run on (the library loaded, not the headers
  // built against): its filters and morphology make the results, so another
  // build of it, a distribution's update for one, makes new keys.
  add(std::string(cv::getVersionString()));
}

CacheKey& CacheKey::add(const void* data, std::size_t size) {
  const auto* p = static_cast<const unsigned char*>(data);
  for (std::size_t i = 0; i < size; ++i) h_ = (h_ ^ p[i]) * kPrime;
  const std::uint64_t n = size;
  for (int k = 0; k < 8; ++k) h_ = (h_ ^ ((n >> (8 * k)) & 0xff)) * kPrime;
  return *this;
}

CacheKey& CacheKey::add(const cv::Mat& m) {
  const int head[3] = {m.type(), m.rows, m.cols};
  add(head, sizeof(head));
  if (m.empty()) return *this;
  const std::size_t row = m.cols * m.elemSize();
  for (int y = 0; y < m.rows; ++y) add(m.ptr(y), row);
  return *this;
}

std::string CacheKey::name() const {
  char hex[17];
  std::snprintf(hex, sizeof(hex), "%016llx", static_cast<unsigned long long>(h_));
  return stage_ + "-" + hex;
}

void StageCache::enable(const std::string& folder, std::uintmax_t max_bytes) {
  std::error_code ec;
  if (folder.empty() || (!fs::create_directories(folder, ec) && !fs::is_directory(folder, ec))) {
    folder_.clear();
    return;
  }
  folder_ = folder;
  max_bytes_ = max_bytes;
}

std::optional<cv::Mat> StageCache::get(const CacheKey& key) const {
  if (!enabled()) return std::nullopt;
  const fs::path p = fs::path(folder_) / (key.name() + ".mat");
  std::ifstream in(p, std::ios::binary);
  if (!in) return std::nullopt;
  std::uint32_t head[4] = {0, 0, 0, 0};
  in.read(reinterpret_cast<char*>(head), sizeof(head));
  if (!in || head[0] != kMagic || head[1] > 1u << 20 || head[2] > 1u << 20) return std::nullopt;
  cv::Mat m(static_cast<int>(head[1]), static_cast<int>(head[2]), static_cast<int>(head[3]));
  in.read(reinterpret_cast<char*>(m.data), static_cast<std::streamsize>(m.total() * m.elemSize()));
  if (!in) return std::nullopt;
  std::error_code ec;
  fs::last_write_time(p, fs::file_time_type::clock::now(), ec);  // recently used
  ++hits_;
  return m;
}

std::optional<nlohmann::json> StageCache::get_json(const CacheKey& key) const {
  if (!enabled()) return std::nullopt;
  const fs::path p = fs::path(folder_) / (key.name() + ".json");
  std::ifstream in(p);
  if (!in) return std::nullopt;
  nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded()) return std::nullopt;
  std::error_code ec;
  fs::last_write_time(p, fs::file_time_type::clock::now(), ec);
  ++hits_;
  return j;
}

namespace {
/// Writes bytes via a temporary file and a rename; false on any failure.
template <class F>
bool store(const fs::path& p, F&& write) {
  const fs::path tmp = p.string() + ".tmp" + std::to_string(getpid());
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return false;
    write(out);
    out.close();  // a failed flush (disk full) must not leave a short entry
    if (!out) {
      std::error_code ec;
      fs::remove(tmp, ec);
      return false;
    }
  }
  std::error_code ec;
  fs::rename(tmp, p, ec);
  if (ec) fs::remove(tmp, ec);
  return !ec;
}
}  // namespace

void StageCache::put(const CacheKey& key, const cv::Mat& value) const {
  if (!enabled() || value.empty()) return;
  const cv::Mat m = value.isContinuous() ? value : value.clone();
  const std::uint32_t head[4] = {kMagic, static_cast<std::uint32_t>(m.rows),
                                 static_cast<std::uint32_t>(m.cols),
                                 static_cast<std::uint32_t>(m.type())};
  if (store(fs::path(folder_) / (key.name() + ".mat"), [&](std::ofstream& out) {
        out.write(reinterpret_cast<const char*>(head), sizeof(head));
        out.write(reinterpret_cast<const char*>(m.data),
                  static_cast<std::streamsize>(m.total() * m.elemSize()));
      }))
    ++stores_, trim();
}

void StageCache::put_json(const CacheKey& key, const nlohmann::json& value) const {
  if (!enabled()) return;
  if (store(fs::path(folder_) / (key.name() + ".json"),
            [&](std::ofstream& out) { out << value.dump(); }))
    ++stores_, trim();
}

void StageCache::trim() const {
  std::error_code ec;
  std::vector<std::pair<fs::file_time_type, fs::path>> files;
  std::uintmax_t total = 0;
  for (const auto& e : fs::directory_iterator(folder_, ec)) {
    if (!e.is_regular_file(ec)) continue;
    total += e.file_size(ec);
    files.emplace_back(e.last_write_time(ec), e.path());
  }
  if (total <= max_bytes_) return;
  std::sort(files.begin(), files.end());
  for (const auto& [t, p] : files) {
    if (total <= max_bytes_) break;
    const std::uintmax_t s = fs::file_size(p, ec);
    if (fs::remove(p, ec)) total -= s;
  }
}

StageCache& stage_cache() {
  static StageCache cache;
  return cache;
}

std::string default_cache_folder() {
  auto env = [](const char* n) {
    const char* v = std::getenv(n);
    return std::string(v ? v : "");
  };
  const std::string flag = env("INKFLOW_CACHE");
  if (flag == "0" || flag == "off") return {};
  if (!env("INKFLOW_CACHE_DIR").empty()) return env("INKFLOW_CACHE_DIR");
  if (!env("XDG_CACHE_HOME").empty()) return env("XDG_CACHE_HOME") + "/inkflow";
  if (!env("HOME").empty()) return env("HOME") + "/.cache/inkflow";
  return {};
}

}  // namespace inkflow
