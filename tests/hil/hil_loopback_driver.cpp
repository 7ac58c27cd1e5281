// Drives the loopback tests of ehsa-hil: two processes against each other on 127.0.0.1.
//   hil_loopback_driver <ehsa-hil> clean|inject|realtime-flood [extra ehsa-hil arguments...]
// 1. starts `ehsa-hil --mode external --listen 0` and reads the port it prints;
// 2. runs `ehsa-hil --mode rig --peer 127.0.0.1:PORT` (lockstep: deterministic) against it;
//    with `inject`, the rig also sends corrupted, duplicated, out-of-order, stale, oversized,
//    truncated, wrong-version, invalid-value datagrams and random garbage after every 7th
//    frame; with `realtime-flood` the
//    rig runs paced at 1 kHz (not in lockstep) and adds 5 garbage datagrams after every 3rd
//    frame on top: the engine side must still drop exactly those and answer every good frame
//    (no timing is asserted; the rig's deadline statistics are only printed);
// 3. runs `ehsa-hil --mode local` with the same arguments;
// 4. checks: frames went both ways, the health lines the rig printed from received reports are
//    the local run's lines byte for byte, the engine side printed the same lines (without the
//    truth the rig side knows), all three report digests (CRC-32 over every report frame) are
//    equal, and the external side's drop counters are exactly what was injected (0 if clean).
// Every child is bounded by a deadline and killed (by its pid) if it overruns.
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <map>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace {

using Clock = std::chrono::steady_clock;
struct Scenario {
  int flights;
  int inject_every;  // 0: none
  int flood;
  bool realtime;
};
constexpr int kInjectedKinds = 9;  // ehsa::hil::InjectedKind::kCount

int failures = 0;
void check(bool ok, const std::string& what) {
  if (!ok) {
    ++failures;
    std::fprintf(stderr, "FAIL: %s\n", what.c_str());
  }
}

struct Child {
  pid_t pid = -1;
  int out_fd = -1;
  std::string output;
  int status = -1;
};

Child spawn(const std::vector<std::string>& args) {
  int p[2];
  if (pipe(p) != 0) {
    std::perror("pipe");
    std::exit(2);
  }
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, p[1], 1);
  posix_spawn_file_actions_adddup2(&fa, p[1], 2);
  posix_spawn_file_actions_addclose(&fa, p[0]);
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  Child c;
  if (posix_spawn(&c.pid, argv[0], &fa, nullptr, argv.data(), environ) != 0) {
    std::perror("posix_spawn");
    std::exit(2);
  }
  posix_spawn_file_actions_destroy(&fa);
  close(p[1]);
  c.out_fd = p[0];
  return c;
}

// Reads the child's output until `until` matches (returns true) or EOF / deadline (false).
bool read_until(Child& c, const std::regex* until, Clock::time_point deadline) {
  char buf[4096];
  while (Clock::now() < deadline) {
    if (until != nullptr && std::regex_search(c.output, *until)) return true;
    pollfd pf{c.out_fd, POLLIN, 0};
    const int r = poll(&pf, 1, 100);
    if (r <= 0) continue;
    const ssize_t n = read(c.out_fd, buf, sizeof buf);
    if (n <= 0) return until == nullptr;  // EOF: what we wanted when reading everything
    c.output.append(buf, static_cast<std::size_t>(n));
  }
  return false;
}

// Collects the rest of the output and the exit status; kills the child at the deadline.
void finish(Child& c, Clock::time_point deadline, const char* name) {
  const bool eof = read_until(c, nullptr, deadline);
  if (!eof) {
    std::fprintf(stderr, "%s did not finish in time: killing pid %d\n", name, c.pid);
    kill(c.pid, SIGKILL);
  }
  close(c.out_fd);
  waitpid(c.pid, &c.status, 0);
  check(eof, std::string(name) + " finished before its deadline");
  check(WIFEXITED(c.status) && WEXITSTATUS(c.status) == 0,
        std::string(name) + " exited with status 0");
}

std::vector<std::string> lines_starting(const std::string& text, const std::string& prefix) {
  std::vector<std::string> out;
  std::istringstream in(text);
  for (std::string l; std::getline(in, l);) {
    if (l.compare(0, prefix.size(), prefix) == 0) out.push_back(l);
  }
  return out;
}

std::string match1(const std::string& text, const std::string& re) {
  std::smatch m;
  if (std::regex_search(text, m, std::regex(re))) return m[1].str();
  return "";
}

long number(const std::string& text, const std::string& re) {
  const std::string s = match1(text, re);
  return s.empty() ? -1 : std::atol(s.c_str());
}

// The engine side has no truth: its line is the local line without "flight N " and " | ...".
std::string engine_view(const std::string& local_line) {
  std::string s = std::regex_replace(local_line, std::regex("^flight +[0-9]+ "), "");
  const auto bar = s.find("  | truth");
  return bar == std::string::npos ? s : s.substr(0, bar);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 3) {
    std::fprintf(stderr, "usage: %s <ehsa-hil> clean|inject [args...]\n", argv[0]);
    return 2;
  }
  const std::string exe = argv[1];
  const std::string mode = argv[2];
  Scenario sc{5, 0, 0, false};
  if (mode == "inject") sc = Scenario{5, 7, 3, false};
  if (mode == "realtime-flood") sc = Scenario{2, 3, 5, true};
  const bool inject = sc.inject_every > 0;
  std::vector<std::string> common;
  for (int i = 3; i < argc; ++i) common.push_back(argv[i]);
  // A short life of the reference BIT: 5 flights with a baseline of 3 (2 and 1 in real time).
  const std::vector<std::string> life = {"--flights", std::to_string(sc.flights),
                                         "--healthy-flights", std::to_string(sc.flights - 2 > 0 ? sc.flights - 2 : 1),
                                         "--seed", "7"};
  auto with = [&](std::vector<std::string> a) {
    a.insert(a.begin(), exe);
    a.insert(a.end(), life.begin(), life.end());
    a.insert(a.end(), common.begin(), common.end());
    return a;
  };
  const auto t0 = Clock::now();
  const auto deadline = t0 + std::chrono::seconds(90);

  Child ext = spawn(with({"--mode", "external", "--listen", "0", "--idle-timeout-s", "1"}));
  const std::regex port_re("listening on 127\\.0\\.0\\.1:([0-9]+)");
  if (!read_until(ext, &port_re, t0 + std::chrono::seconds(60))) {
    kill(ext.pid, SIGKILL);
    waitpid(ext.pid, nullptr, 0);
    std::fprintf(stderr, "external side printed no port:\n%s\n", ext.output.c_str());
    return 1;
  }
  const std::string port = match1(ext.output, "listening on 127\\.0\\.0\\.1:([0-9]+)");
  std::vector<std::string> rig_args = {"--mode", "rig", "--peer", "127.0.0.1:" + port};
  if (inject) {
    rig_args.insert(rig_args.end(), {"--inject-every", std::to_string(sc.inject_every),
                                     "--inject-flood", std::to_string(sc.flood)});
  }
  if (sc.realtime) rig_args.push_back("--realtime");
  Child rig = spawn(with(rig_args));
  finish(rig, deadline, "rig");
  finish(ext, deadline, "external");
  Child local = spawn(with({"--mode", "local"}));
  finish(local, deadline, "local");

  // Health lines: rig (from received reports) == local; engine side == local minus truth.
  const auto local_lines = lines_starting(local.output, "flight ");
  const auto rig_lines = lines_starting(rig.output, "flight ");
  const auto ext_lines = lines_starting(ext.output, "usage ");
  check(local_lines.size() == static_cast<std::size_t>(sc.flights),
        "local printed one health line per flight, got " + std::to_string(local_lines.size()));
  check(rig_lines == local_lines, "rig health lines equal the local ones byte for byte");
  std::vector<std::string> expected_ext;
  for (const auto& l : local_lines) expected_ext.push_back(engine_view(l));
  check(ext_lines == expected_ext, "engine-side health lines equal the local ones");

  const std::string digest_re = "report digest crc32 (0x[0-9A-F]{8})";
  const std::string d_local = match1(local.output, digest_re);
  check(!d_local.empty(), "local printed a report digest");
  check(match1(rig.output, digest_re) == d_local, "rig report digest equals local");
  check(match1(ext.output, digest_re) == d_local, "external report digest equals local");

  const long frames = number(local.output, "frames ([0-9]+), reports");
  check(frames > 0 && frames % sc.flights == 0,
        "local ran equal flights, got " + std::to_string(frames) + " frames");
  check(number(rig.output, "frames ([0-9]+), reports ([0-9]+)") == frames, "rig sent every frame");
  check(number(rig.output, "frames [0-9]+, reports ([0-9]+)") == frames,
        "rig received a report for every frame");
  check(number(ext.output, "frames ([0-9]+), reports") == frames,
        "external accepted exactly the good frames");
  check(number(ext.output, "datagrams sent ([0-9]+)") == frames, "external sent one report each");
  check(number(rig.output, "report timeouts ([0-9]+)") == 0, "no report timed out");

  // Drop counters on the engine side: one per kind and injection point, garbage as bad magic.
  const long points = inject ? frames / sc.inject_every : 0;
  const long flood = sc.flood;
  const std::map<std::string, long> expected = {
      {"truncated", points},     {"oversized", points},  {"bad_magic", points * (1 + flood)},
      {"bad_version", points},   {"bad_length", 0},      {"bad_crc", points},
      {"invalid_value", points},      {"new", frames},        {"gap", 0},
      {"duplicate", points},     {"out_of_order", points}, {"stale", points},
      {"lost", 0}};
  for (const auto& [name, n] : expected) {
    const long got = number(ext.output, " " + name + " ([0-9]+)");
    check(got == n, "external counted " + name + " = " + std::to_string(n) + ", got " +
                        std::to_string(got));
  }
  check(number(ext.output, "received ([0-9]+)") == frames + points * (kInjectedKinds + flood),
        "external received every datagram the rig sent");
  check(number(ext.output, "dropped ([0-9]+):") == points * (kInjectedKinds + flood),
        "external dropped exactly the injected datagrams");

  if (failures != 0) {
    std::fprintf(stderr, "---- external ----\n%s\n---- rig ----\n%s\n---- local ----\n%s\n",
                 ext.output.c_str(), rig.output.c_str(), local.output.c_str());
    return 1;
  }
  if (sc.realtime) {
    std::printf("rig timing (not asserted):\n%s\n",
                match1(rig.output, "(timing:\n(?:  [^\n]*\n)+)").c_str());
  }
  std::printf("loopback %s: ok (%ld frames, digest %s, %ld injection points)\n", mode.c_str(),
              frames, d_local.c_str(), points);
  return 0;
}
