// Issue 18: a bounded mutation fuzzer for every parser of user files (the
// project file, strokes.json, polygon and scribble files, GLB import). The
// project is built with GCC, so this is the "bounded mutation loop",
// not libFuzzer: seeds from a committed corpus are mutated (bytes, and JSON
// tokens swapped for hostile values) and handed to the reader the commands
// use. A reader must return or throw InputError; anything else (another
// exception, a signal, an input that takes longer than the hang limit) is a
// finding: the input is kept in the output folder and the run exits 1.
//
//   inkflow_fuzz TARGET --corpus DIR [--seconds S] [--seed N] [--out DIR]
//   TARGET: project | strokes | polygons | scribbles | glb
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/pipeline/animation_pipeline.h"
#include "app/pipeline/input_checks.h"
#include "core/error.h"
#include "core/stroke_io.h"
#include "walkthrough/gltf_import.h"

namespace fs = std::filesystem;
using namespace inkflow;

namespace {

/// Readers by target name; each takes the path of the mutated input.
std::function<void(const std::string&)> reader_for(const std::string& target) {
  if (target == "project") return [](const std::string& p) { pipeline::read_project_file(p); };
  if (target == "strokes") return [](const std::string& p) { read_strokes_file(p); };
  if (target == "polygons") return [](const std::string& p) { pipeline::read_polygons_file(p); };
  if (target == "scribbles")
    return [](const std::string& p) { pipeline::read_scribbles_file(p, 640, 480); };
  if (target == "glb") return [](const std::string& p) { read_glb_scene(p); };
  return {};
}

/// Values that have broken parsers: overflow, NaN text, int limits, deep nesting.
const std::vector<std::string> kHostile = {
    "0",          "-1",       "1e999",       "-1e308",   "2147483647", "-2147483649", "1e-320",
    "NaN",        "Infinity", "99999999999", "-0",       "4294967296", "0.5",         "\"\"",
    "null",       "true",     "[]",          "{}",       "[[0,0]]",    "[[1e9,1e9]]", "\"\\u0000\"",
    "[[[[[[[[[[", "]]]]",     "{\"a\":",     "1e+3000x", "\"\\ud800\""};

class Mutator {
 public:
  explicit Mutator(unsigned seed) : rng_(seed) {}

  std::string mutate(std::string s, const std::vector<std::string>& seeds) {
    const int n = 1 + static_cast<int>(rng_() % 6);
    for (int k = 0; k < n; ++k) s = one(std::move(s), seeds);
    if (s.size() > (1u << 20)) s.resize(1u << 20);  // inputs stay under 1 MB
    return s;
  }

 private:
  std::size_t pick(std::size_t n) { return n ? rng_() % n : 0; }

  std::string one(std::string s, const std::vector<std::string>& seeds) {
    switch (rng_() % 9) {
      case 0:  // flip a bit
        if (!s.empty()) s[pick(s.size())] ^= static_cast<char>(1u << (rng_() % 8));
        return s;
      case 1:  // a random byte
        if (!s.empty()) s[pick(s.size())] = static_cast<char>(rng_());
        return s;
      case 2: {  // delete a range
        if (s.empty()) return s;
        const std::size_t a = pick(s.size()),
                          len = 1 + pick(std::min<std::size_t>(64, s.size() - a));
        s.erase(a, len);
        return s;
      }
      case 3: {  // duplicate a range
        if (s.empty()) return s;
        const std::size_t a = pick(s.size()),
                          len = 1 + pick(std::min<std::size_t>(256, s.size() - a));
        s.insert(pick(s.size()), s.substr(a, len));
        return s;
      }
      case 4: {  // splice with another seed
        const std::string& o = seeds[pick(seeds.size())];
        if (o.empty() || s.empty()) return s;
        return s.substr(0, pick(s.size())) + o.substr(pick(o.size()));
      }
      case 5:
      case 6:
      case 7: {  // a number, string or literal token swapped for a hostile value
        const std::vector<std::pair<std::size_t, std::size_t>> tokens = json_tokens(s);
        if (tokens.empty()) return s;
        const auto [a, len] = tokens[pick(tokens.size())];
        s.replace(a, len, kHostile[pick(kHostile.size())]);
        return s;
      }
      default: {  // a hostile value inserted anywhere
        s.insert(pick(s.size() + 1), kHostile[pick(kHostile.size())]);
        return s;
      }
    }
  }

  /// (offset, length) of numbers, strings and literals (a rough JSON lexer).
  static std::vector<std::pair<std::size_t, std::size_t>> json_tokens(const std::string& s) {
    std::vector<std::pair<std::size_t, std::size_t>> t;
    for (std::size_t i = 0; i < s.size() && t.size() < 100000;) {
      const char c = s[i];
      if (c == '"') {
        std::size_t j = i + 1;
        while (j < s.size() && s[j] != '"') j += s[j] == '\\' ? 2 : 1;
        j = std::min(j + 1, s.size());
        t.emplace_back(i, j - i);
        i = j;
      } else if (c == '-' || (c >= '0' && c <= '9') || (c >= 'a' && c <= 'z')) {
        std::size_t j = i;
        while (j < s.size() && std::strchr("-+.eE0123456789abcdefghijklmnopqrstuvwxyz", s[j])) ++j;
        t.emplace_back(i, j - i);
        i = j;
      } else {
        ++i;
      }
    }
    return t;
  }

  std::mt19937 rng_;
};

std::string read_all(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream o;
  o << in.rdbuf();
  return o.str();
}

// What the signal handler and the watchdog print (set before each input).
char g_current[4096];
std::atomic<long long> g_started_ms{0};

void on_signal(int sig) {
  const char head[] = "inkflow_fuzz: FINDING: signal on the input kept at ";
  (void)!write(2, head, sizeof head - 1);
  (void)!write(2, g_current, std::strlen(g_current));
  (void)!write(2, "\n", 1);
  std::signal(sig, SIG_DFL);
  std::raise(sig);
}

long long now_ms() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(
             std::chrono::steady_clock::now().time_since_epoch())
      .count();
}

int usage() {
  std::cerr << "usage: inkflow_fuzz project|strokes|polygons|scribbles|glb --corpus DIR "
               "[--seconds S] [--seed N] [--out DIR] [--hang-ms MS]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string target = argv[1];
  std::string corpus, out = fs::temp_directory_path().string();
  double seconds = 10;
  unsigned seed = 1;
  long long hang_ms = 10000;
  for (int i = 2; i + 1 < argc; i += 2) {
    const std::string k = argv[i], v = argv[i + 1];
    if (k == "--corpus")
      corpus = v;
    else if (k == "--seconds")
      seconds = std::stod(v);
    else if (k == "--seed")
      seed = static_cast<unsigned>(std::stoul(v));
    else if (k == "--out")
      out = v;
    else if (k == "--hang-ms")
      hang_ms = std::stoll(v);
    else
      return usage();
  }
  const auto read = reader_for(target);
  if (!read || corpus.empty() || !fs::is_directory(corpus)) return usage();
  std::vector<std::string> seeds;
  std::vector<std::string> exts;
  for (const auto& e : fs::directory_iterator(corpus))
    if (e.is_regular_file()) {
      seeds.push_back(read_all(e.path()));
      exts.push_back(e.path().extension().string());
    }
  if (seeds.empty()) {
    std::cerr << "inkflow_fuzz: " << corpus << ": no seed files\n";
    return 2;
  }
  fs::create_directories(out);
  const std::string input =
      (fs::path(out) / ("fuzz_" + target + "_" + std::to_string(getpid()) + exts[0])).string();
  std::snprintf(g_current, sizeof g_current, "%s", input.c_str());
#if defined(__SANITIZE_ADDRESS__)
  // Under AddressSanitizer its own report says more than ours would.
  std::fprintf(stderr, "inkflow_fuzz: inputs are written to %s\n", input.c_str());
#else
  for (int sig : {SIGSEGV, SIGABRT, SIGFPE, SIGBUS, SIGILL}) std::signal(sig, on_signal);
#endif
  // The watchdog: one input longer than hang_ms is a hang.
  std::atomic<bool> done{false};
  std::thread watchdog([&] {
    while (!done) {
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
      const long long s = g_started_ms;
      if (s && now_ms() - s > hang_ms) {
        std::fprintf(stderr, "inkflow_fuzz: FINDING: hang (> %lld ms) on the input kept at %s\n",
                     hang_ms, g_current);
        std::_Exit(1);
      }
    }
  });
  Mutator mutator(seed);
  std::mt19937 pick(seed ^ 0x9e3779b9u);
  const long long end = now_ms() + static_cast<long long>(seconds * 1000);
  long long runs = 0, accepted = 0, refused = 0;
  int status = 0;
  std::vector<std::string> pool = seeds;  // accepted mutants join the seeds
  while (now_ms() < end) {
    const std::string& base = pool[pick() % pool.size()];
    // Every 16th run feeds a seed as it is (each must be accepted or refused cleanly too).
    const std::string data = runs % 16 == 0 ? base : mutator.mutate(base, pool);
    {
      std::ofstream f(input, std::ios::binary | std::ios::trunc);
      f.write(data.data(), static_cast<std::streamsize>(data.size()));
    }
    g_started_ms = now_ms();
    bool ok = false;
    try {
      read(input);
      ok = true;
    } catch (const InputError&) {
      ++refused;
    } catch (const std::exception& e) {
      std::cerr << "inkflow_fuzz: FINDING: not an InputError (" << e.what()
                << ") on the input kept at " << input << "\n";
      status = 1;
      break;
    }
    g_started_ms = 0;
    ++runs;
    if (ok) {
      ++accepted;
      if (pool.size() < 256 && data != base) pool.push_back(data);
    }
  }
  done = true;
  watchdog.join();
  if (status == 0) fs::remove(input);
  std::printf(
      "inkflow_fuzz %s: %lld inputs in %.0f s (%lld accepted, %lld refused with a "
      "message), %s\n",
      target.c_str(), runs, seconds, accepted, refused,
      status ? "a finding" : "no crash, no hang, no other exception");
  return status;
}
