#include "traj/io/batch.hpp"

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

#include <poll.h>
#include <sys/stat.h>

#include <fmt/format.h>

#include "scenario_detail.hpp"
#include "traj/io/error.hpp"
#include "traj/io/limits.hpp"
#include "traj/io/writers.hpp"

namespace traj::io {

using detail::json;

namespace {
bool blank(std::string_view s) { return s.find_first_not_of(" \t\r\n") == std::string_view::npos; }

std::string location(const Document& d) {
  return d.line > 0 ? fmt::format("{}:{}", d.source, d.line) : d.source;
}
}  // namespace

DocumentReader::DocumentReader(const std::string& path) : path_(path) {
  if (path == "-") {
    f_ = stdin;
  } else {
    f_ = std::fopen(path.c_str(), "rb");
    if (!f_) throw IoError(fmt::format("{}: cannot open: {}", path, std::strerror(errno)));
    owned_ = true;
    base_dir_ = std::filesystem::path(path).parent_path().string();
  }
  struct stat st {};
  regular_ = fstat(fileno(f_), &st) == 0 && S_ISREG(st.st_mode);
}

bool DocumentReader::more_ready() const {
  if (done_ || !jsonl_) return false;
  if (regular_) return true;
  pollfd p{fileno(f_), POLLIN, 0};
  return poll(&p, 1, 0) > 0;
}

DocumentReader::~DocumentReader() {
  if (owned_) std::fclose(f_);
}

// One line, with a bound: no line (a newline-free /dev/zero, say) grows
// past the input limit, and a single document counts as one file.
bool DocumentReader::read_line(std::string& line) {
  line.clear();
  int c = 0;
  bool any = false;
  newline_ = false;
  // Characters gather in a block and join the line a block at a time.
  char block[512];
  std::size_t n = 0;
  const auto flush = [&]() {
    line.append(block, n);
    n = 0;
    if (line.size() > kMaxFileBytes || (!jsonl_ && bytes_ + line.size() > kMaxFileBytes)) {
      throw IoError(fmt::format("{}: larger than 64 MiB", path_));
    }
  };
  while ((c = getc_unlocked(f_)) != EOF) {
    any = true;
    if (c == '\n') {
      newline_ = true;
      break;
    }
    block[n++] = static_cast<char>(c);
    if (n == sizeof block) flush();
  }
  flush();
  if (std::ferror(f_)) throw IoError(fmt::format("{}: read error: {}", path_, std::strerror(errno)));
  if (!any) return false;
  bytes_ += line.size() + 1;
  ++line_no_;
  return true;
}

bool DocumentReader::next(Document& d) {
  if (done_) return false;
  d.source = path_;
  d.base_dir = base_dir_;
  d.index = count_;
  if (!started_) {
    started_ = true;
    std::string head, line;
    while (read_line(line)) {
      head += line;
      if (newline_) head += '\n';  // as in the file, so a message's line:column is the file's
      if (blank(line)) continue;
      // A complete value on one line: JSON Lines. (A NUL byte would end the value early:
      // such a file is one document, and its parse names the byte.)
      if (line.find('\0') == std::string::npos && json::accept(line)) {
        jsonl_ = true;
        d.text = std::move(line);
        d.line = line_no_;
        ++count_;
        return true;
      }
      break;
    }
    // One document: the rest of the file.
    while (read_line(line)) {
      head += line;
      if (newline_) head += '\n';
    }
    done_ = true;
    d.text = std::move(head);
    d.line = 0;
    ++count_;
    return true;
  }
  if (!jsonl_) return false;
  while (read_line(d.text)) {
    if (blank(d.text)) continue;
    d.line = line_no_;
    ++count_;
    return true;
  }
  done_ = true;
  return false;
}

void parse_document_entries(const Document& d, const std::vector<Override>& overrides,
                            std::vector<BatchEntry>& out) {
  SourceInfo src{d.source, d.base_dir};
  json doc;
  try {
    doc = detail::parse_document(d.text, d.source, d.line);
  } catch (const InputError& e) {
    out.push_back(BatchEntry{std::nullopt, e.what(), d.index, false});
    return;
  }
  auto one = [&](json& j, const std::string& prefix, std::size_t index, bool from_array) {
    BatchEntry e;
    e.index = index;
    e.from_array = from_array;
    try {
      for (const Override& o : overrides) detail::apply_scenario_override(j, o);
      e.scenario = detail::build_scenario(j, prefix, src, index);
    } catch (const InputError& err) {
      e.error = fmt::format("{}: {}", location(d), err.what());
      e.unreadable_file = err.unreadable_file;
    }
    out.push_back(std::move(e));
  };
  if (doc.is_array()) {
    if (doc.empty()) {
      out.push_back(BatchEntry{std::nullopt, fmt::format("{}: empty batch: the array holds no scenarios", location(d)), 0,
                               true});
      return;
    }
    for (std::size_t i = 0; i < doc.size(); ++i) one(doc[i], fmt::format("[{}]", i), i, true);
  } else {
    one(doc, "", d.index, false);
  }
}

void append_error_json(std::string& out, const Document& d, const BatchEntry& e) {
  JsonWriter j(out);
  j.begin_object().field("index", e.index).field("source", d.source);
  if (d.line > 0) j.field("line", d.line);
  j.field("status", "error").field("error", e.error).end_object();
  out += '\n';
}

void append_error_csv(std::string& out, const BatchEntry& e) {
  append_csv_field(out, e.error);  // like any CSV text field
  out += ",error";
  // The remaining columns of the summary header stay empty.
  const std::string header = summary_csv_header();
  std::size_t commas = 0;
  for (char ch : header) commas += ch == ',';
  for (std::size_t i = 1; i < commas; ++i) out += ',';
  out += '\n';
}

}  // namespace traj::io
