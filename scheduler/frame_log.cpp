#include "scheduler/frame_log.h"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "common/error.h"

namespace verge::sched {
namespace {

std::vector<std::string> Split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  for (char c : s) {
    if (c == sep) {
      out.push_back(cur);
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(cur);
  return out;
}

constexpr int kColumns = 14;

// Names may hold ',' ':' and ';' (e.g. the condition "pbin=2,nb=1"): those
// and '%' are written as %XX.
std::string Escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == ',' || c == ':' || c == ';' || c == '%')
      out += fmt::format("%{:02X}", static_cast<unsigned>(static_cast<unsigned char>(c)));
    else
      out += c;
  }
  return out;
}

std::string Unescape(const std::string& s) {
  std::string out;
  for (size_t i = 0; i < s.size(); ++i) {
    if (s[i] == '%' && i + 2 < s.size()) {
      out += static_cast<char>(std::stoi(s.substr(i + 1, 2), nullptr, 16));
      i += 2;
    } else {
      out += s[i];
    }
  }
  return out;
}

}  // namespace

std::string FrameLogHeader() {
  return "frame,start_s,policy,plans,predicted_utility,realised_utility,grants,outcomes,requirements,"
         "requirements_met,deadline_misses,shortened,decision_us,tasks\n";
}

std::string FrameLogRow(const FrameRecord& f) {
  std::string decisions, tasks;
  for (double us : f.decision_us) decisions += fmt::format("{}{:.1f}", decisions.empty() ? "" : ";", us);
  for (const TaskPlan& tp : f.tasks) {
    std::string curve;
    for (double u : tp.utility) curve += fmt::format("{}{:.6f}", curve.empty() ? "" : "/", u);
    tasks += fmt::format("{}{}:{}:{}:{}:{}:{}", tasks.empty() ? "" : ";", Escape(tp.task), tp.cycles,
                         tp.realised ? fmt::format("{:.6f}", *tp.realised) : std::string("-"), Escape(tp.condition),
                         tp.weight, curve);
  }
  return fmt::format("{},{:.6f},{},{},{:.6f},{:.6f},{},{},{},{},{},{},{},{}\n", f.frame, f.start_s, f.policy, f.plans,
                     f.predicted_utility, f.realised_utility, f.grants, f.outcomes, f.requirements, f.requirements_met,
                     f.deadline_misses, f.shortened, decisions, tasks);
}

std::vector<FrameRecord> ReadFrameLog(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path, "cannot be read");
  std::vector<FrameRecord> out;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1 || line.empty()) continue;  // header
    const std::string where = fmt::format("{}: line {}", path, number);
    const auto cols = Split(line, ',');
    if (static_cast<int>(cols.size()) != kColumns)
      throw InputError(where, fmt::format("{} columns, expected {}", cols.size(), kColumns));
    FrameRecord f;
    try {
      f.frame = std::stoull(cols[0]);
      f.start_s = std::stod(cols[1]);
      f.policy = cols[2];
      f.plans = std::stoi(cols[3]);
      f.predicted_utility = std::stod(cols[4]);
      f.realised_utility = std::stod(cols[5]);
      f.grants = std::stoi(cols[6]);
      f.outcomes = std::stoi(cols[7]);
      f.requirements = std::stoi(cols[8]);
      f.requirements_met = std::stoi(cols[9]);
      f.deadline_misses = std::stoi(cols[10]);
      f.shortened = std::stoi(cols[11]);
      if (!cols[12].empty())
        for (const auto& d : Split(cols[12], ';')) f.decision_us.push_back(std::stod(d));
      if (!cols[13].empty()) {
        for (const auto& t : Split(cols[13], ';')) {
          const auto parts = Split(t, ':');
          if (parts.size() != 4 && parts.size() != 6)
            throw InputError(where, "task entry '" + t + "' is not name:cycles:realised:condition[:weight:utility]");
          TaskPlan tp;
          tp.task = Unescape(parts[0]);
          tp.cycles = std::stoi(parts[1]);
          if (parts[2] != "-") tp.realised = std::stod(parts[2]);
          tp.condition = Unescape(parts[3]);
          if (parts.size() == 6) {
            tp.weight = std::stod(parts[4]);
            if (!parts[5].empty())
              for (const auto& u : Split(parts[5], '/')) tp.utility.push_back(std::stod(u));
          }
          f.tasks.push_back(std::move(tp));
        }
      }
    } catch (const std::logic_error& e) {  // std::invalid_argument, std::out_of_range
      throw InputError(where, std::string("not a number where one is expected (") + e.what() + ")");
    }
    out.push_back(std::move(f));
  }
  return out;
}

}  // namespace verge::sched
