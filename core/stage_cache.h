// A content-addressed cache of expensive stage results (issue 13, "Prepared
// once"): the texture-true background of an animation and the objects'
// Intelligent Scissors outlines, keyed by a hash of everything they are made
// from (the painting's pixels, the masks, the points, the options), so a
// second `shot`, `view`, `scene`, `tour` or `web` of the same project skips
// them and any change of the painting or the project makes new keys.
// Off unless a command turns it on (tests and the library run without it).
// A key names its stage with a version ("background-v1"): bump it whenever
// the stage's algorithm changes, or old entries would be read back. Every key
// holds the loaded OpenCV's version string too (cv::getVersionString()).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>
#include <optional>
#include <string>

namespace inkflow {

/// A 64-bit hash of several parts, for cache keys (FNV-1a over each part's
/// bytes and its length).
class CacheKey {
 public:
  explicit CacheKey(const std::string& stage);
  CacheKey& add(const void* data, std::size_t size);
  CacheKey& add(const std::string& text) { return add(text.data(), text.size()); }
  /// A matrix: its type, size and every pixel.
  CacheKey& add(const cv::Mat& m);
  CacheKey& add(double v) { return add(&v, sizeof(v)); }
  /// "stage-0123456789abcdef".
  std::string name() const;

 private:
  std::string stage_;
  std::uint64_t h_ = 1469598103934665603ull;
};

/// The process's cache (a folder of files named by key).
class StageCache {
 public:
  /// Turns the cache on in folder (made when missing); empty = off.
  /// max_bytes: when a store takes the folder above it, the least recently
  /// used entries are removed.
  void enable(const std::string& folder, std::uintmax_t max_bytes = 2ull << 30);
  void disable() { folder_.clear(); }
  bool enabled() const { return !folder_.empty(); }
  const std::string& folder() const { return folder_; }

  /// The stored matrix of key, or nothing (off, missing, unreadable).
  std::optional<cv::Mat> get(const CacheKey& key) const;
  std::optional<nlohmann::json> get_json(const CacheKey& key) const;
  /// Stores (atomically; failures are ignored: a cache never fails a run).
  void put(const CacheKey& key, const cv::Mat& value) const;
  void put_json(const CacheKey& key, const nlohmann::json& value) const;

  /// Entries read and written since start (for tests and messages).
  int hits() const { return hits_; }
  int stores() const { return stores_; }

 private:
  void trim() const;
  std::string folder_;
  std::uintmax_t max_bytes_ = 0;
  mutable int hits_ = 0, stores_ = 0;
};

/// The one cache of this process.
StageCache& stage_cache();

/// The default folder: $INKFLOW_CACHE_DIR, else $XDG_CACHE_HOME/inkflow,
/// else $HOME/.cache/inkflow; empty when none can be named or
/// INKFLOW_CACHE is "0" or "off".
std::string default_cache_folder();

}  // namespace inkflow
