#pragma once
// The one output writer. Every file a subcommand writes (-o of every
// subcommand, montecarlo --samples-out, stdout) goes through Output; what it
// does depends on what the path names when it is opened:
//
//  - "" or "-", or the very file our stdout (or stderr) is open on, as
//    /dev/stdout and /proc/self/fd/1 are: that stream, written in place.
//  - a FIFO, character or block device (or a symlink to one: /dev/null,
//    /dev/full): opened and written in place, never replaced. A socket cannot
//    be opened and is an IoError, never replaced either.
//  - a regular file, or a path that does not exist yet: written to
//    "FINAL.tmpPID" beside it and renamed onto it by commit(). The temporary
//    is removed on any error, when the Output dies without commit(), and by
//    SIGINT/SIGTERM/SIGHUP (TempFileGuard). A symlink (or a chain of them) is
//    followed to its final target, and the temporary is written beside that
//    target and renamed onto it: the symlink itself is never replaced.
//  - a directory, or a path under a missing directory or a regular file
//    ("file.txt/out.csv"): IoError before anything is written.
//
// Writing is buffered (one write per ~64 KiB). In place (stdout, FIFO,
// device) the data goes out in line-aligned chunks, and a signal arriving
// during a chunk takes effect after it, so a reader sees whole lines only.
// Every open, write, close or rename error, ENOSPC included, throws
// io::IoError ("PATH: write error: No space left on device"), which main maps
// to exit 3. In place, what was written before the error stays written; a
// regular file is left as it was.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "command_line.hpp"
#include "signals.hpp"

namespace traj::cli {

class Output {
 public:
  explicit Output(const std::string& path);  // throws io::IoError
  ~Output();                                 // without commit(): nothing more is written, the temporary is removed
  Output(const Output&) = delete;
  Output& operator=(const Output&) = delete;

  void write(std::string_view data);
  void commit();  // writes what is buffered; closes; renames the temporary into place

 private:
  void write_lines(std::string_view data);  // in place: whole lines, one chunk at a time
  void write_raw(std::string_view data);
  [[noreturn]] void fail(const char* what, int err);

  std::string path_;   // as given, for messages
  std::string final_;  // the regular file the temporary replaces (symlinks followed)
  std::string tmp_;    // empty: written in place
  std::string buf_;
  std::optional<TempFileGuard> guard_;
  int fd_ = -1;
  bool own_fd_ = false;  // false for stdout and stderr
  bool done_ = false;
};

// The whole of `data` through Output: open, write, commit.
void write_output(const std::string& path, std::string_view data);

// Throws io::InputError (exit 2, before anything is computed or written) when
// `path`, the value of output option `option` ("-o"), is the same file as one
// of `inputs` (symlinks and hard links followed): writing it would replace the
// input. "" and "-" are never an input's file.
void refuse_overwriting_inputs(const std::string& path, const std::vector<std::string>& inputs,
                               std::string_view option);

// Registers an output option the same way for every subcommand (-o,--output
// unless `name` says otherwise); `what` starts the help text ("Write the
// statistics"), which goes on to say how FILE is written.
Option* add_output_option(Command& app, std::string& path, const std::string& what,
                          const std::string& name = "-o,--output");

}  // namespace traj::cli
