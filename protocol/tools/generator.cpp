// hil_protocol_gen: writes the generated parts of protocol/SPEC.md, the golden vectors in
// fixtures/protocol/ and the Wireshark dissector protocol/wireshark/hilbench.lua from the
// message table. --check compares instead of writing (exit 1 on any
// difference), which is what CI and the conformance tests rely on.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <string_view>

#include "hil/protocol/golden.hpp"
#include "hil/protocol/wireshark_dissector.hpp"

namespace {

namespace fs = std::filesystem;
namespace text = hil::protocol::text;

bool read_file(const fs::path& path, std::string& content) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    return false;
  }
  std::ostringstream buffer;
  buffer << in.rdbuf();
  content = buffer.str();
  return true;
}

bool write_file(const fs::path& path, const std::string& content) {
  std::error_code ignored;  // a directory that cannot be made shows as the open failing below
  fs::create_directories(path.parent_path(), ignored);
  std::ofstream out(path, std::ios::binary);
  out << content;
  return static_cast<bool>(out);
}

// Expected content of every generated file, keyed by path.
bool expected_files(const fs::path& root, std::map<fs::path, std::string>& files) {
  std::string spec;
  const fs::path spec_path = root / text::kSpecPath;
  if (!read_file(spec_path, spec)) {
    std::fprintf(stderr, "hil_protocol_gen: cannot read %s; is --root the repository root?\n",
                 spec_path.string().c_str());
    return false;
  }
  const auto spliced = text::splice_generated(spec, text::render_spec_tables());
  if (!spliced.ok()) {
    std::fprintf(stderr, "hil_protocol_gen: %s\n", spliced.error().c_str());
    return false;
  }
  files[spec_path] = spliced.value();
  files[root / text::kDissectorPath] = text::render_wireshark_dissector();
  for (const auto& message : hil::protocol::messages()) {
    files[root / text::kVectorDir / text::vector_file_name(message)] = text::render_vector_file(message);
  }
  return true;
}

int usage(const char* why) {
  std::fprintf(stderr,
               "hil_protocol_gen: %s\n"
               "usage: hil_protocol_gen [--root DIR] [--check]\n"
               "  --root DIR  repository root (default .)\n"
               "  --check     compare instead of writing; exit 1 if a file differs\n",
               why);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  fs::path root = ".";
  bool check = false;
  for (int i = 1; i < argc; ++i) {
    const std::string_view arg = argv[i];
    if (arg == "--check") {
      check = true;
    } else if (arg == "--root" && i + 1 < argc) {
      root = argv[++i];
    } else if (arg == "--help" || arg == "-h") {
      usage("generates protocol/SPEC.md tables, fixtures/protocol/*.vec and protocol/wireshark/hilbench.lua");
      return 0;
    } else {
      return usage(("unknown argument '" + std::string(arg) + "'").c_str());
    }
  }
  std::map<fs::path, std::string> files;
  if (!expected_files(root, files)) {
    return 2;
  }
  int differing = 0;
  for (const auto& [path, content] : files) {
    std::string current;
    const bool same = read_file(path, current) && current == content;
    if (check) {
      if (!same) {
        std::printf("out of date: %s\n", path.string().c_str());
        ++differing;
      }
    } else if (!same && !write_file(path, content)) {
      std::fprintf(stderr, "hil_protocol_gen: cannot write %s\n", path.string().c_str());
      return 2;
    }
  }
  const fs::path vector_dir = root / text::kVectorDir;
  for (const auto& entry : fs::directory_iterator(vector_dir)) {
    if (entry.path().extension() == ".vec" && files.count(entry.path()) == 0) {
      std::printf("stale vector file (no such message): %s\n", entry.path().string().c_str());
      ++differing;
    }
  }
  if (check && differing > 0) {
    std::printf("%d generated file(s) differ; regenerate with: %s\n", differing,
                std::string(text::kRegenerateCommand).c_str());
    return 1;
  }
  return differing > 0 ? 1 : 0;
}
