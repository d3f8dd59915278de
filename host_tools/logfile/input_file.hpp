// read_input_file: the bytes of a file the user named (a log, model, scenario, accident.json,
// profile trace), or the reason it cannot be read in the user's terms — "PATH: is a directory,
// expected a model file" — instead of the stream library's "basic_filebuf::underflow error",
// which names no file, or an empty read that parses as an empty input. Every reader of a
// user-named file goes through it and throws its own error type with the message.
// Header-only (shared by logfile, sysid, fieldsim and replay without a link dependency). Host only.
#pragma once
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>

namespace rvp::logfile {

// True if `path` names a file that exists and is no directory; else false and *error =
// "PATH: why (expected WHAT)". For readers that open the file themselves.
inline bool check_input_file(const std::string& path, const std::string& what, std::string* error) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) {
    *error = path + ": no such file (expected " + what + ")";
    return false;
  }
  if (fs::is_directory(st)) {
    *error = path + ": is a directory, expected " + what;
    return false;
  }
  return true;
}

// True and the whole file in *bytes (a std::string or std::vector<uint8_t>: a card image is read
// once, not copied), or false and *error = "PATH: why (expected a WHAT)".
template <class Bytes>
bool read_input_file(const std::string& path, const std::string& what, Bytes* bytes, std::string* error) {
  namespace fs = std::filesystem;
  if (!check_input_file(path, what, error)) return false;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    *error = path + ": cannot open " + what + " (permissions?)";
    return false;
  }
  std::error_code size_ec;
  const auto size = fs::file_size(path, size_ec);
  if (!size_ec) bytes->reserve(static_cast<size_t>(size));
  bytes->assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) {
    *error = path + ": read failed (" + what + ")";
    return false;
  }
  return true;
}

// Model files in protobuf text form: `rvplayer sysid` writes FILE.txt next to FILE; .txtpb and
// .pbtxt are the usual names for hand-written ones. Any other name is read as binary.
inline bool is_text_model_path(const std::string& path) {
  auto ends = [&](const char* s) {
    const std::string suffix(s);
    return path.size() > suffix.size() && path.compare(path.size() - suffix.size(), suffix.size(), suffix) == 0;
  };
  return ends(".txt") || ends(".txtpb") || ends(".pbtxt");
}

}  // namespace rvp::logfile
