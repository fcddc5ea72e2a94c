// The log lines are logfmt (common/log.h): a parser that follows the logfmt
// grammar (key=value pairs, values bare or double-quoted with \" and \\
// escapes) reads every line back into the fields a call site wrote.
#include <gtest/gtest.h>

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "common/log.h"

namespace verge::log {
namespace {

// key=value pairs of one logfmt line, in order; fails the test on bad syntax.
std::vector<std::pair<std::string, std::string>> ParseLogfmt(const std::string& line) {
  std::vector<std::pair<std::string, std::string>> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && line[i] == ' ') ++i;
    if (i >= line.size()) break;
    const size_t eq = line.find('=', i);
    EXPECT_NE(eq, std::string::npos) << "a key without '=' at " << i << " in: " << line;
    if (eq == std::string::npos) return out;
    const std::string key = line.substr(i, eq - i);
    EXPECT_EQ(key.find_first_of(" \""), std::string::npos) << "bad key '" << key << "' in: " << line;
    i = eq + 1;
    std::string value;
    if (i < line.size() && line[i] == '"') {
      ++i;
      bool closed = false;
      for (; i < line.size(); ++i) {
        if (line[i] == '\\' && i + 1 < line.size()) {
          const char e = line[++i];
          value += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'r' ? '\r' : e;
        } else if (line[i] == '"') {
          closed = true;
          ++i;
          break;
        } else {
          value += line[i];
        }
      }
      EXPECT_TRUE(closed) << "unterminated quote in: " << line;
      EXPECT_TRUE(i >= line.size() || line[i] == ' ') << "text after a closing quote in: " << line;
    } else {
      const size_t end = line.find(' ', i);
      value = line.substr(i, end == std::string::npos ? std::string::npos : end - i);
      EXPECT_EQ(value.find('"'), std::string::npos) << "a bare value with a quote in: " << line;
      i = end == std::string::npos ? line.size() : end;
    }
    out.emplace_back(key, value);
  }
  return out;
}

std::map<std::string, std::string> Fields(const std::string& line) {
  std::map<std::string, std::string> m;
  for (auto& [k, v] : ParseLogfmt(line)) {
    EXPECT_EQ(m.count(k), 0u) << "key '" << k << "' twice in: " << line;
    m[k] = v;
  }
  return m;
}

TEST(Log, FieldsWrittenIntoTheMessageBecomeLogfmtFields) {
  const auto f = Fields(FormatLogfmtBody("grant timing id=7:3 k=1 recv_to_setpoint_us=812"));
  EXPECT_EQ(f.at("msg"), "grant timing");
  EXPECT_EQ(f.at("id"), "7:3");
  EXPECT_EQ(f.at("k"), "1");
  EXPECT_EQ(f.at("recv_to_setpoint_us"), "812");
  EXPECT_EQ(FormatLogfmtBody("grant timing id=7:3 k=1"), "msg=\"grant timing\" id=7:3 k=1");
  EXPECT_EQ(FormatLogfmtBody("stop frames=3"), "msg=stop frames=3");
}

TEST(Log, QuotedValuesKeepTheirSpacesAndEscapes) {
  const auto f = Fields(FormatLogfmtBody(
      "rejected sample topic=verge/cycle_grant reason='width x height: 640 x 480' note=\"say \\\"no\\\"\""));
  EXPECT_EQ(f.at("msg"), "rejected sample");
  EXPECT_EQ(f.at("reason"), "width x height: 640 x 480");
  EXPECT_EQ(f.at("note"), "say \"no\"");
  EXPECT_EQ(f.at("topic"), "verge/cycle_grant");
}

TEST(Log, FreeWordsAfterFieldsStayInTheMessageInOrder) {
  const auto f = Fields(FormatLogfmtBody("axis=vergence booted and enabled position_deg=5.000"));
  EXPECT_EQ(f.at("msg"), "booted and enabled");
  EXPECT_EQ(f.at("axis"), "vergence");
  EXPECT_EQ(f.at("position_deg"), "5.000");
}

TEST(Log, HeaderKeysAreNeverRepeatedAndOddTextIsEscaped) {
  // A call site's own msg= joins the message; ts=, level=, comp=, part= stay words.
  const auto f = Fields(FormatLogfmtBody("lost task=a msg=\"no grants\" level=x"));
  EXPECT_EQ(f.at("msg"), "lost no grants level=x");
  EXPECT_EQ(f.at("task"), "a");
  EXPECT_EQ(f.count("level"), 0u);
  // Quotes, backslashes, control characters and '=' inside free text.
  const auto g = Fields(FormatLogfmtBody("path \"C:\\dir\" =odd\nline two"));
  EXPECT_EQ(g.at("msg"), "path \"C:\\dir\" =odd\nline two");
  EXPECT_EQ(Fields(FormatLogfmtBody("")).at("msg"), "");
  EXPECT_EQ(LogfmtValue(""), "\"\"");
  EXPECT_EQ(LogfmtValue("a=b"), "\"a=b\"");
  EXPECT_EQ(LogfmtValue("plain"), "plain");
}

TEST(Log, EveryLineOfARealLoggerIsLogfmtWithTheHeaderFirst) {
  Init("test_log", "info");
  auto log = Get("part.x");
  testing::internal::CaptureStderr();
  log->warn("frame timeout seq={} waited_s={:.3f}", 12, 0.5);
  log->info("node {}: heartbeat lost (none for {} s) reason='{}'", 19, 0.35, "a b");
  log->debug("not shown at info");
  log->error("{}", "plain failure text");
  const std::string out = testing::internal::GetCapturedStderr();
  std::vector<std::string> lines;
  for (size_t at = 0; at < out.size();) {
    const size_t nl = out.find('\n', at);
    lines.push_back(out.substr(at, nl - at));
    at = nl == std::string::npos ? out.size() : nl + 1;
  }
  ASSERT_EQ(lines.size(), 3u) << out;
  const std::vector<std::string> levels{"warn", "info", "error"};
  for (size_t i = 0; i < lines.size(); ++i) {
    const auto pairs = ParseLogfmt(lines[i]);
    ASSERT_GE(pairs.size(), 5u) << lines[i];
    EXPECT_EQ(pairs[0].first, "ts");
    EXPECT_EQ(pairs[1], (std::pair<std::string, std::string>{"level", levels[i]}));
    EXPECT_EQ(pairs[2], (std::pair<std::string, std::string>{"comp", "test_log"}));
    EXPECT_EQ(pairs[3], (std::pair<std::string, std::string>{"part", "part.x"}));
    EXPECT_EQ(pairs[4].first, "msg");
    Fields(lines[i]);  // no key twice
  }
  EXPECT_EQ(Fields(lines[0]).at("seq"), "12");
  EXPECT_EQ(Fields(lines[0]).at("msg"), "frame timeout");
  EXPECT_EQ(Fields(lines[1]).at("msg"), "node 19: heartbeat lost (none for 0.35 s)");
  EXPECT_EQ(Fields(lines[1]).at("reason"), "a b");
  EXPECT_EQ(Fields(lines[2]).at("msg"), "plain failure text");
}

}  // namespace
}  // namespace verge::log
