#include "hmd_planner/evaluation/episode_journal.h"

#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

namespace hmd_planner {

namespace {

const char* const kFormat = "hmd_eval episodes/1 ";
constexpr int kFields = 11;

std::string episodeLine(const EpisodeResult& e) {
  char line[512];
  std::snprintf(line, sizeof(line), "%llu %.17g %.17g %d %.17g %d %.17g %.17g %d %d %d\n",
                static_cast<unsigned long long>(e.seed), e.episode_return, e.score, e.start_level,
                e.plan_seconds, e.replans, e.replan_seconds, e.feasibility, e.first_arrival,
                e.steps, e.terminated ? 1 : 0);
  return line;
}

bool parseEpisode(const std::string& line, EpisodeResult& e) {
  std::istringstream in(line);
  unsigned long long seed = 0;
  int terminated = 0;
  in >> seed >> e.episode_return >> e.score >> e.start_level >> e.plan_seconds >> e.replans >>
      e.replan_seconds >> e.feasibility >> e.first_arrival >> e.steps >> terminated;
  if (!in || (terminated != 0 && terminated != 1)) return false;
  std::string rest;
  if (in >> rest) return false;
  e.seed = seed;
  e.terminated = terminated == 1;
  return true;
}

}  // namespace

EpisodeJournal::EpisodeJournal(std::string path, std::string identity)
    : path_(std::move(path)), identity_(std::move(identity)) {
  if (identity_.find('\n') != std::string::npos) {
    throw std::invalid_argument("episode journal " + path_ + ": identity must be one line");
  }
  if (std::filesystem::exists(path_)) read();
  if (!std::filesystem::exists(path_)) start();
}

void EpisodeJournal::read() {
  std::ifstream in(path_, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t header_end = text.find('\n');
  if (header_end == std::string::npos || text.substr(0, header_end) != kFormat + identity_) {
    // Another planner's or protocol's episodes (or a file torn before its header ended): kept
    // for whoever wants them, out of this evaluation's way.
    std::filesystem::rename(path_, path_ + ".stale");
    set_aside_ = true;
    return;
  }
  size_t begin = header_end + 1;
  int line_number = 1;
  while (begin < text.size()) {
    ++line_number;
    const size_t end = text.find('\n', begin);
    if (end == std::string::npos) break;  // torn by a kill mid-write: that episode reruns
    EpisodeResult episode;
    if (!parseEpisode(text.substr(begin, end - begin), episode)) {
      throw std::runtime_error("episode journal " + path_ + ": line " +
                               std::to_string(line_number) + " is not an episode (expected " +
                               std::to_string(kFields) +
                               " fields: seed return score start_level plan_seconds replans "
                               "replan_seconds feasibility first_arrival steps terminated)");
    }
    finished_[episode.seed] = episode;
    begin = end + 1;
  }
  if (begin < text.size()) {
    // Drop the torn tail so the next record starts on a line of its own.
    std::filesystem::resize_file(path_, begin);
  }
}

void EpisodeJournal::start() {
  std::ofstream out(path_, std::ios::binary | std::ios::trunc);
  out << kFormat << identity_ << "\n";
  if (!out) throw std::runtime_error("episode journal " + path_ + ": could not write");
}

void EpisodeJournal::record(const EpisodeResult& episode) {
  const std::string line = episodeLine(episode);
  std::FILE* file = std::fopen(path_.c_str(), "ab");
  if (file == nullptr) throw std::runtime_error("episode journal " + path_ + ": could not open");
  const bool written = std::fwrite(line.data(), 1, line.size(), file) == line.size() &&
                       std::fflush(file) == 0 && ::fsync(::fileno(file)) == 0;
  std::fclose(file);
  if (!written) throw std::runtime_error("episode journal " + path_ + ": could not write");
  finished_[episode.seed] = episode;
}

void EpisodeJournal::remove() { std::filesystem::remove(path_); }

}  // namespace hmd_planner
