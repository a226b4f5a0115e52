#pragma once
/// @file
/// Atomic, all-or-nothing file output: every file cfplan writes appears complete or not at all,
/// and the files of one command appear together or not at all.
///
/// An OutputTransaction stages each output in a temporary file next to it, named
/// `.<name>.tmp.XXXXXX` (the name shortened so that the temporary fits the file system's
/// NAME_MAX), and Commit() renames them into place only after every one was written and synced.
/// Until then (an exception, an early return, a signal handled by
/// RemoveOutputTemporariesOnSignals) the temporaries are removed and existing files are untouched.
///
/// What may be written: a new file in an existing directory, or an existing regular file, which
/// is replaced. A symbolic link to a regular file is followed: the file it points to is replaced
/// and the link stays. Everything else is refused before anything is written: a directory, a
/// device (`/dev/null` is never replaced), a FIFO, a socket, a dangling symbolic link or one to
/// a non-regular file, the same file staged twice in one transaction.

#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace cfplan {

/// One output file of an OutputTransaction, written (buffered) to its temporary.
class StagedFile {
 public:
  ~StagedFile();
  StagedFile(const StagedFile&) = delete;
  StagedFile& operator=(const StagedFile&) = delete;

  /// Appends `bytes` to the file. @throws InputError naming the file and the system error
  /// (e.g. "No space left on device").
  void Write(std::string_view bytes);
  /// The path as given to OutputTransaction::Stage.
  const std::string& path() const { return path_; }

 private:
  friend class OutputTransaction;
  StagedFile(std::string path, std::string what, std::string target, std::string temporary, int fd,
             int registry_slot);
  void Flush();
  void WriteAll(std::string_view bytes);
  void Finish();   // flush, fsync, close
  void Discard();  // close, remove the temporary
  std::string Prefix() const;

  std::string path_;       // as given
  std::string what_;       // names the output in messages ("--out"), may be empty
  std::string target_;     // the file replaced (a symbolic link resolved)
  std::string temporary_;  // the temporary beside target_
  int fd_ = -1;
  int registry_slot_ = -1;
  bool renamed_ = false;
  std::string buffer_;
};

/// The output files of one command, written to temporaries and renamed into place together.
class OutputTransaction {
 public:
  OutputTransaction();
  /// Removes the temporaries of an uncommitted transaction.
  ~OutputTransaction();
  OutputTransaction(const OutputTransaction&) = delete;
  OutputTransaction& operator=(const OutputTransaction&) = delete;

  /// Checks that `path` may be written (see the file comment) and creates its temporary, so that
  /// a bad output path fails before any work is done.
  /// @param what names the output in messages (an option such as "--out"), or "".
  /// @returns the file to write through; it lives as long as the transaction.
  /// @throws InputError naming `what`, `path` and the reason.
  StagedFile& Stage(const std::string& path, const std::string& what);

  /// Flushes and syncs every staged file, then renames each over its path, then syncs the
  /// directories. @pre not committed yet.
  /// @throws InputError naming the file when writing or syncing fails (then nothing is renamed
  ///         and every temporary is removed), or when a rename fails (only a concurrent change
  ///         of the directory makes a rename fail: files renamed before it stay).
  void Commit();

  /// True after a successful Commit().
  bool committed() const { return committed_; }

 private:
  std::vector<std::unique_ptr<StagedFile>> files_;
  std::vector<std::string> keys_;  // canonical target of each staged file
  bool committed_ = false;
};

/// Writes `contents` to `path` atomically: an OutputTransaction of one file.
/// @throws InputError naming `path` and the reason (see OutputTransaction::Stage and Commit).
void WriteFileAtomically(const std::string& path, std::string_view contents);

/// Installs handlers for SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGPIPE, SIGABRT, SIGSEGV, SIGBUS,
/// SIGFPE and SIGILL that remove the temporaries of every uncommitted transaction and then let
/// the signal take the action it had before (so the process ends as it would have, with the
/// signal's exit status). A signal that was ignored stays ignored. For programs (the `cfplan`
/// tool); a library never installs handlers on its own. Idempotent.
void RemoveOutputTemporariesOnSignals();

/// Removes the temporaries of every uncommitted transaction of the process now (for fatal-error
/// paths: std::terminate handlers, aborts). Async-signal-safe; never throws.
void RemoveOutputTemporaries() noexcept;

}  // namespace cfplan
