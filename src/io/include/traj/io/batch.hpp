#pragma once
// Many scenarios as a stream: a file (or stdin) holds one JSON document (a
// scenario object, or an array of them) or JSON Lines (one scenario per
// line). Documents are read one at a time so memory does not grow with the
// number of scenarios, and each scenario parses on its own: a bad one is an
// error entry in place, never the end of the batch.
#include <cstddef>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "traj/io/scenario.hpp"

#include "traj/api.hpp"

namespace traj TRAJ_API {
namespace io {

// One JSON document of a source: a JSON Lines line, or a whole file.
struct Document {
  std::string text;
  std::string source;     // file name, "-" for stdin, "--set"
  std::string base_dir;   // relative table paths resolve here
  std::size_t index = 0;  // documents before this one in its source
  std::size_t line = 0;   // 1-based line (JSON Lines), 0 for a whole file
};

// Splits a file into documents. JSON Lines is detected when the first
// non-blank line is a complete JSON value by itself; otherwise the whole
// file is one document (pretty-printed objects and arrays).
class DocumentReader {
 public:
  explicit DocumentReader(const std::string& path);  // "-" = stdin; throws IoError
  ~DocumentReader();
  DocumentReader(const DocumentReader&) = delete;
  DocumentReader& operator=(const DocumentReader&) = delete;

  // The next document; false at the end. Throws IoError on a read error.
  bool next(Document& d);
  bool json_lines() const { return jsonl_; }
  // Whether next() can go on now without waiting for a writer: a regular
  // file, or a pipe or terminal with input waiting (poll). A batch of
  // JSON Lines gathers only such documents, so a stream is answered line by
  // line as its lines come.
  bool more_ready() const;

 private:
  bool read_line(std::string& line);
  std::string path_, base_dir_;
  std::FILE* f_ = nullptr;
  bool owned_ = false, started_ = false, jsonl_ = false, done_ = false;
  bool newline_ = false;  // the last line read ended with a newline
  bool regular_ = false;  // a regular file (never waits for a writer)
  std::size_t line_no_ = 0, count_ = 0;
  std::size_t bytes_ = 0;  // read so far (a single document is limited to io::kMaxFileBytes)
};

// One scenario of a document, or why it is not one.
struct BatchEntry {
  std::optional<Scenario> scenario;
  std::string error;        // one line naming the source and JSON path
  std::size_t index = 0;    // position in its source (array element or JSON Lines document)
  bool from_array = false;  // the document was an array (a batch in one file)
  bool unreadable_file = false;  // the error is a file the scenario names that could not be read (InputError's)
};

// Parses a document: one entry for an object (or malformed JSON), one per
// element for an array (also on a JSON Lines line; index is then the element),
// each validated separately. Never throws InputError.
void parse_document_entries(const Document& d, const std::vector<Override>& overrides, std::vector<BatchEntry>& out);

// {"index":i,"source":"f","line":n,"error":"..."} and a newline.
void append_error_json(std::string& out, const Document& d, const BatchEntry& e);
// A summary CSV row whose name column holds the message and status "error".
void append_error_csv(std::string& out, const BatchEntry& e);

}  // namespace io
}  // namespace traj
