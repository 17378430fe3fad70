#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "hmd_planner/evaluation/evaluation.h"

namespace hmd_planner {

//! The finished episodes of one evaluation, a line each, appended as each episode ends, so an
//! evaluation that was killed resumes at the seeds it had not finished instead of running them
//! all again (Diffuser's protocol on a walker runs ~30 min per episode on one core).
//!
//! The file's first line is the identity the episodes ran under (the planner's files and the
//! protocol, as the caller writes it): an episode depends on nothing else but its seed, so a
//! journal of the same identity resumes with any seed count. A journal of another identity is
//! moved aside to `<path>.stale`, never deleted, and a new one starts. A torn last line (the
//! process killed mid-write) is dropped; any other malformed line is refused naming the file and
//! the line.
//!
//! Kept per episode: the scalar results (seed, return, score, timings, steps, termination), not
//! the visited states or the plan, so an episode read back has empty `executed` and `planned`.
class EpisodeJournal {
 public:
  EpisodeJournal(std::string path, std::string identity);

  const std::string& path() const { return path_; }
  //! The finished episodes read from the file and recorded since, by seed.
  const std::map<uint64_t, EpisodeResult>& finished() const { return finished_; }
  //! Whether opening moved a journal of another identity to `<path>.stale`.
  bool setAside() const { return set_aside_; }

  //! Runs `seed` again even though the file holds it (a caller that needs its states).
  void forget(uint64_t seed) { finished_.erase(seed); }
  //! Appends one finished episode and flushes it to disk before returning.
  void record(const EpisodeResult& episode);
  //! Deletes the file, once the evaluation's results are written elsewhere.
  void remove();

 private:
  void read();
  void start();

  std::string path_;
  std::string identity_;
  std::map<uint64_t, EpisodeResult> finished_;
  bool set_aside_ = false;
};

}  // namespace hmd_planner
