#include "core/parallel/mpi_start_report.hpp"

#include <fcntl.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "core/parallel/petsc_session.hpp"

namespace meshfree {

namespace {

// The most text the watcher keeps: Open MPI's reports are a few kilobytes.
constexpr std::size_t kMaxReport = 1 << 16;

void write_all(int fd, const std::string& text) {
  std::size_t done = 0;
  while (done < text.size()) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return;
    done += static_cast<std::size_t>(n);
  }
}

// Reads what is there; false at the end of the pipe.
bool read_some(int fd, std::string& text) {
  char buffer[4096];
  for (;;) {
    const ssize_t n = ::read(fd, buffer, sizeof buffer);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0 && errno == EAGAIN) return true;
    if (n <= 0) return false;
    if (text.size() < kMaxReport) text.append(buffer, static_cast<std::size_t>(n));
  }
}

// The lines of a report.
std::vector<std::string> lines_of(const std::string& report) {
  std::vector<std::string> lines;
  std::size_t at = 0;
  while (at < report.size()) {
    std::size_t end = report.find('\n', at);
    if (end == std::string::npos) end = report.size();
    lines.push_back(report.substr(at, end - at));
    at = end + 1;
  }
  return lines;
}

// A line without the process tags Open MPI's logs start with ("[host:pid] [[job,0],0] ") and
// without its "*** " marks; tagged says whether it had a tag.
std::string untagged(const std::string& line, bool& tagged) {
  std::size_t at = line.find_first_not_of(' ');
  tagged = false;
  while (at != std::string::npos && at < line.size() && line[at] == '[') {
    const std::size_t close = line.find("] ", at);
    if (close == std::string::npos) break;
    tagged = true;
    at = line.find_first_not_of(' ', close + 2);
  }
  if (at == std::string::npos) return "";
  if (line.compare(at, 4, "*** ") == 0) at += 4;
  return line.substr(at);
}

// One block of Open MPI's help text (untagged lines between rules of dashes): its first
// sentence and its indented detail lines ("  mca_pml_base_open() failed").
struct HelpBlock {
  std::string sentence;
  std::string details;
};

// Open MPI's generic block ("It looks like MPI_INIT failed for some reason; ..."), whose first
// sentence says nothing of the cause; its details do.
bool generic(const HelpBlock& block) {
  return block.sentence.find("failed for some reason") != std::string::npos;
}

// The help blocks of a report, in the order they arrived, and the first of its tagged "***"
// lines and its first line, for a report without help text (the start-up may die before its
// daemon delivers it).
struct ParsedReport {
  std::vector<HelpBlock> blocks;
  std::string marked, first;
};

ParsedReport parse(const std::string& report) {
  ParsedReport parsed;
  HelpBlock block;
  bool sentence_done = false;
  const auto close_block = [&] {
    if (!block.sentence.empty()) parsed.blocks.push_back(block);
    block = HelpBlock{};
    sentence_done = false;
  };
  for (const std::string& line : lines_of(report)) {
    bool tagged = false;
    const std::string text = untagged(line, tagged);
    if (text.empty() || text.find_first_not_of("- ") == std::string::npos) {
      if (text.find("---") != std::string::npos) close_block();
      continue;
    }
    if (parsed.first.empty()) parsed.first = text;
    if (tagged) {
      if (parsed.marked.empty() && line.find("*** ") != std::string::npos) parsed.marked = text;
      continue;
    }
    if (line.front() == ' ') {
      block.details += (block.details.empty() ? "" : " ") + text;
      continue;
    }
    if (sentence_done) continue;
    block.sentence += (block.sentence.empty() ? "" : " ") + text;
    const std::size_t stop = block.sentence.find(". ");
    if (stop != std::string::npos) block.sentence.resize(stop + 1);
    sentence_done = block.sentence.back() == '.';
  }
  close_block();
  return parsed;
}

}  // namespace

// Double quotes become single ones: the line quotes the reason.
std::string mpi_start_reason(const std::string& report) {
  const ParsedReport parsed = parse(report);
  std::string said;
  for (const HelpBlock& block : parsed.blocks)
    if (!generic(block)) {
      said = block.sentence;
      break;
    }
  if (said.empty() && !parsed.blocks.empty()) {
    const HelpBlock& block = parsed.blocks.front();
    said = block.details.empty() ? block.sentence : block.sentence + " " + block.details;
  }
  if (said.empty()) said = !parsed.marked.empty() ? parsed.marked : parsed.first;
  for (char& c : said)
    if (c == '"') c = '\'';
  return said;
}

namespace {

// The watcher's end: the run's private MPI session folder removed once the run has ended.
[[noreturn]] void watcher_exit(const std::string& folder) {
  if (!folder.empty()) {
    std::error_code ignored;
    std::filesystem::remove_all(folder, ignored);
  }
  ::_exit(0);
}

// The watcher: collects the start-up's text until the run says it started (a byte on the life
// pipe) or dies (its end, with no byte), then passes the text on or sums it up in one line;
// after a start it relays the text pipe until every writer has closed it and, with a session
// folder, waits for the run's end (the life pipe's) to remove the folder.
[[noreturn]] void watch(int text_read, int life_read, int out, const std::string& folder) {
  std::signal(SIGINT, SIG_IGN);  // a Ctrl-C ends the run; the watcher ends with its writers
  std::signal(SIGTERM, SIG_IGN);
  ::close(STDIN_FILENO);
  ::close(STDOUT_FILENO);
  ::fcntl(text_read, F_SETFL, ::fcntl(text_read, F_GETFL) | O_NONBLOCK);
  std::string text;
  bool started = false, text_open = true;
  for (;;) {
    pollfd fds[2] = {{text_read, POLLIN, 0}, {life_read, POLLIN, 0}};
    if (::poll(fds, 2, -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    if (fds[0].revents) text_open = read_some(text_read, text);
    if (fds[1].revents) {
      char byte = 0;
      started = ::read(life_read, &byte, 1) == 1;
      break;
    }
    if (!text_open) break;  // every writer gone: the run too, or it will say so now
  }
  if (!started && !text_open) {
    char byte = 0;
    started = ::read(life_read, &byte, 1) == 1;
  }
  if (text_open) text_open = read_some(text_read, text);
  if (!started) {
    // A SIGINT or SIGTERM inside the start-up ends the run at once (core/common/interrupt) with
    // its own line, which then says why, whatever the start-up wrote on its way down.
    const std::size_t interrupted = text.find("meshfree: interrupted by SIG");
    if (interrupted != std::string::npos) {
      write_all(out, text.substr(interrupted, text.find('\n', interrupted) + 1 - interrupted));
      watcher_exit(folder);
    }
    if (!text.empty()) {
      const char* full = std::getenv("MESHFREE_MPI_REPORT");
      if (full && std::string(full) == "1")
        write_all(out, text);
      else
        write_all(out, "meshfree: MPI could not start (exit 1): Open MPI says \"" +
                           mpi_start_reason(text) +
                           "\" (its whole report with MESHFREE_MPI_REPORT=1)\n");
    }
    watcher_exit(folder);
  }
  write_all(out, text);
  ::fcntl(text_read, F_SETFL, ::fcntl(text_read, F_GETFL) & ~O_NONBLOCK);
  while (text_open) {
    text.clear();
    text_open = read_some(text_read, text);
    write_all(out, text);
  }
  for (char byte = 0; !folder.empty();) {
    const ssize_t n = ::read(life_read, &byte, 1);
    if (n == 0 || (n < 0 && errno != EINTR)) break;
  }
  watcher_exit(folder);
}

}  // namespace

MpiStartReport::MpiStartReport(const std::string& session_folder) {
  if (launched_by_mpirun()) return;
  int text[2], life[2];
  if (::pipe(text) != 0) return;
  if (::pipe2(life, O_CLOEXEC) != 0) {
    ::close(text[0]);
    ::close(text[1]);
    return;
  }
  saved_stderr_ = ::fcntl(STDERR_FILENO, F_DUPFD_CLOEXEC, 0);
  if (saved_stderr_ >= 0) watcher_ = ::fork();
  if (watcher_ == 0) {
    ::close(text[1]);
    ::close(life[1]);
    watch(text[0], life[0], saved_stderr_, session_folder);
  }
  ::close(text[0]);
  ::close(life[0]);
  if (watcher_ < 0) {
    ::close(text[1]);
    ::close(life[1]);
    if (saved_stderr_ >= 0) ::close(saved_stderr_);
    saved_stderr_ = -1;
    return;
  }
  text_write_ = text[1];
  life_write_ = life[1];
  keep_life_ = !session_folder.empty();
  ::dup2(text_write_, STDERR_FILENO);
}

void MpiStartReport::started() {
  if (watcher_ <= 0) return;
  ::dup2(saved_stderr_, STDERR_FILENO);
  ::close(saved_stderr_);
  ::close(text_write_);
  const char byte = 1;
  while (::write(life_write_, &byte, 1) < 0 && errno == EINTR) {
  }
  // With a session folder the life pipe stays open until the process ends, however it ends:
  // the watcher then removes the folder.
  if (!keep_life_) ::close(life_write_);
  saved_stderr_ = text_write_ = life_write_ = -1;
  // The watcher ends with the daemon (at MPI's end) or with the run; reaped by whoever waits.
  watcher_ = -1;
}

MpiStartReport::~MpiStartReport() { started(); }

}  // namespace meshfree
