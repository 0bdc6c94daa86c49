// Copyright (c) 2026 The Meccano_3 authors.
// SPDX-License-Identifier: GPL-3.0-or-later
//
// The files of one run, complete or absent: each is written to a temporary name in its target's
// folder, and the targets are replaced only when every file was written whole.

#ifndef CGAL_MECCANO_3_IO_OUTPUT_FILES_H
#define CGAL_MECCANO_3_IO_OUTPUT_FILES_H

#include <CGAL/license/Meccano_3.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>
#include <vector>

#if defined(__unix__) || defined(__APPLE__)
#include <signal.h>
#include <unistd.h>
#endif

namespace CGAL {
namespace Meccano_3 {
namespace IO {

/// \ingroup PkgMeccano3IO
/// Files written together: `write()` writes each one to a temporary file next to its target (flushed
/// and closed, its stream state checked), `commit()` renames them all over their targets. Until then,
/// and whenever a write fails, no target is touched; the temporaries left are removed by `discard()`
/// or the destructor. A target that exists and is not a regular file (a device, a pipe) is written
/// directly, since it cannot be replaced; its write is still checked.
class Output_files
{
public:
  Output_files() = default;
  Output_files(const Output_files&) = delete;
  Output_files& operator=(const Output_files&) = delete;
  ~Output_files() { discard(); }

  /// Writes `target` through `writer(std::ostream&) -> bool`. Returns false, with `error()`, when the
  /// file cannot be created, the writer returns false or the stream fails.
  template <class Writer>
  bool write(const std::string& target, const Writer& writer)
  {
    namespace fs = std::filesystem;
    std::error_code ec;
    const bool special = fs::exists(target, ec) && !fs::is_regular_file(target, ec);
    const std::string file = special ? target : temporary_name(target);
    if(!special) pending_.push_back({file, target});
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    if(!out) return failed("cannot create " + file + ": " + std::strerror(errno));
    const bool written = writer(out);
    out.flush();
    out.close();
    if(!written || out.fail()) return failed("could not write " + target + " (disk full, or no permission?)");
    return true;
  }

  /// Renames every temporary over its target (with the signals held, so that a run is not stopped
  /// halfway through). Returns false, with `error()`, if one cannot be renamed.
  bool commit()
  {
#if defined(__unix__) || defined(__APPLE__)
    sigset_t all, before;
    sigfillset(&all);
    sigprocmask(SIG_BLOCK, &all, &before);
#endif
    bool renamed = true;
    for(std::size_t k = 0; k < pending_.size() && renamed; ++k)
      if(std::rename(pending_[k].first.c_str(), pending_[k].second.c_str()) != 0)
        renamed = failed("could not rename " + pending_[k].first + " to " + pending_[k].second + ": " + std::strerror(errno));
      else
        pending_[k].first.clear();
    discard();
#if defined(__unix__) || defined(__APPLE__)
    sigprocmask(SIG_SETMASK, &before, nullptr);
#endif
    return renamed;
  }

  /// Removes the temporaries not yet renamed.
  void discard()
  {
    for(const auto& p : pending_)
      if(!p.first.empty()) std::remove(p.first.c_str());
    pending_.clear();
  }

  const std::string& error() const { return error_; }

private:
  bool failed(const std::string& message)
  {
    if(error_.empty()) error_ = message;
    return false;
  }

  // "folder/.name.tmp-PID-K": hidden, in the target's folder (a rename does not cross file systems).
  std::string temporary_name(const std::string& target) const
  {
    const std::filesystem::path path(target);
    long pid = 0;
#if defined(__unix__) || defined(__APPLE__)
    pid = static_cast<long>(getpid());
#endif
    return (path.parent_path() / ("." + path.filename().string() + ".tmp-" + std::to_string(pid) + "-" +
                                  std::to_string(pending_.size())))
      .string();
  }

  std::vector<std::pair<std::string, std::string>> pending_; // temporary (empty once renamed), target
  std::string error_;
};

} // namespace IO
} // namespace Meccano_3
} // namespace CGAL

#endif // CGAL_MECCANO_3_IO_OUTPUT_FILES_H
