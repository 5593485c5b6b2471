#include "app/output/replay_file.hpp"

#include <cstring>
#include <fstream>

#include "app/scenario/limits.hpp"
#include "app/scenario/yaml_node.hpp"

namespace robosmc::app {
namespace {

// ---- writing: native byte order, as the endianness marker says ----
template <typename T>
void put(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  out.append(b, sizeof(T));
}
void put_string(std::string& out, std::string_view s) {
  put(out, static_cast<std::uint32_t>(s.size()));
  out.append(s);
}
void put_vector(std::string& out, const Vector& v) {
  for (Eigen::Index i = 0; i < v.size(); ++i) put(out, v[i]);
}
char* put_raw(char* at, const Vector& v) noexcept {
  std::memcpy(at, v.data(), sizeof(double) * static_cast<std::size_t>(v.size()));
  return at + sizeof(double) * static_cast<std::size_t>(v.size());
}

// ---- reading: every size checked against its limit and the bytes left, before use ----
class Cursor {
 public:
  Cursor(std::string_view bytes, const std::string& name) : bytes_(bytes), name_(name) {}
  [[noreturn]] void fail(const std::string& what) const {
    throw ScenarioError(name_ + ": " + what);
  }
  std::size_t left() const noexcept { return bytes_.size() - at_; }
  std::size_t at() const noexcept { return at_; }
  void need(std::uint64_t n, const char* what) const {
    if (n > left())
      fail("truncated: " + std::string(what) + " needs " + std::to_string(n) + " bytes at byte " +
           std::to_string(at_) + ", the file has " + std::to_string(left()) + " more");
  }
  template <typename T>
  T get(const char* what) {
    need(sizeof(T), what);
    T v;
    std::memcpy(&v, bytes_.data() + at_, sizeof(T));
    at_ += sizeof(T);
    return v;
  }
  std::uint32_t count(const char* what, std::uint32_t limit) {
    const auto n = get<std::uint32_t>(what);
    if (n > limit)
      fail(std::string(what) + " = " + std::to_string(n) + " is over the limit of " +
           std::to_string(limit));
    return n;
  }
  std::string string(const char* what, std::uint32_t limit = kMaxReplayString) {
    const std::uint32_t n = count(what, limit);
    need(n, what);
    std::string s(bytes_.substr(at_, n));
    at_ += n;
    return s;
  }
  Vector vector(std::uint32_t n, const char* what) {
    need(std::uint64_t{8} * n, what);
    Vector v(n);
    std::memcpy(v.data(), bytes_.data() + at_, 8 * std::size_t{n});
    at_ += 8 * std::size_t{n};
    return v;
  }

 private:
  std::string_view bytes_;
  const std::string& name_;
  std::size_t at_ = 0;
};

}  // namespace

std::string encode_replay_header(const ReplayHeader& h) {
  std::string out;
  put_string(out, h.scenario_path);
  put_string(out, h.scenario_text);
  put_string(out, h.scenario_sha256);
  put(out, static_cast<std::uint32_t>(h.overrides.size()));
  for (const auto& o : h.overrides) put_string(out, o);
  put_string(out, h.controller);
  put_string(out, h.type);
  put(out, h.dof);
  put(out, h.sample_time);
  put_vector(out, h.q0);
  put_vector(out, h.qdot0);
  put(out, static_cast<std::uint32_t>(h.signal_names.size()));
  for (const auto& s : h.signal_names) put_string(out, s);
  return out;
}

void ReplayRecorder::begin(const Controller& controller, Eigen::Index samples) {
  header_.dof = static_cast<std::uint32_t>(controller.dof());
  header_.signal_names = controller.signal_names();
  // a file `robosmc replay` could not read is refused before the run
  const std::uint64_t bytes = static_cast<std::uint64_t>(samples) * replay_sample_bytes(header_.dof);
  if (bytes + encode_replay_header(header_).size() + 24 > kMaxReplayBytes)
    throw ScenarioError("--record: " + header_.controller + "'s replay file would hold " +
                        std::to_string(samples) + " samples of " +
                        std::to_string(replay_sample_bytes(header_.dof)) +
                        " bytes, over the replay files' limit of 1 GiB (docs/replay.md)");
  body_.assign(static_cast<std::size_t>(samples) * replay_sample_bytes(header_.dof), '\0');
  used_ = 0;
  samples_ = 0;
}

void ReplayRecorder::on_update(const ControlInput& in, const Vector& tau, Status status) noexcept {
  const std::size_t bytes = replay_sample_bytes(header_.dof);
  if (used_ + bytes > body_.size()) return;  // more updates than begin() announced: not recorded
  char* at = body_.data() + used_;
  std::memcpy(at, &in.t, 8);
  at += 8;
  for (const Vector* v : {&in.measured.q, &in.measured.qdot, &in.reference.q, &in.reference.qdot,
                          &in.reference.qddot, &in.reference.qdddot, &tau})
    at = put_raw(at, *v);
  *at = static_cast<char>(status);
  used_ += bytes;
  ++samples_;
}

std::string ReplayRecorder::file_bytes() const {
  std::string out(kReplayMagic, sizeof kReplayMagic);
  put(out, kReplayVersion);
  put(out, kReplayEndianness);
  out += encode_replay_header(header_);
  put(out, samples_);
  out.append(body_.data(), used_);
  return out;
}

ReplayFile::ReplayFile(std::string bytes, std::string name) : bytes_(std::move(bytes)) {
  Cursor c(bytes_, name);
  if (bytes_.size() > kMaxReplayBytes)
    c.fail("larger than the limit of " + std::to_string(kMaxReplayBytes) + " bytes");
  c.need(sizeof kReplayMagic, "the magic number");
  if (std::memcmp(bytes_.data(), kReplayMagic, sizeof kReplayMagic) != 0)
    c.fail("not a robosmc replay file (wrong magic number; expected \"RSMCRPL\")");
  (void)c.get<std::uint64_t>("the magic number");
  const auto version = c.get<std::uint32_t>("the version");
  const auto endianness = c.get<std::uint32_t>("the endianness marker");
  if (endianness != kReplayEndianness)
    c.fail(endianness == 0x04030201 ? "written on a machine of the other byte order"
                                    : "bad endianness marker");
  if (version != kReplayVersion)
    c.fail("version " + std::to_string(version) + " is not supported (this robosmc reads " +
           std::to_string(kReplayVersion) + ")");
  ReplayHeader& h = header_;
  h.scenario_path = c.string("the scenario path");
  h.scenario_text = c.string("the scenario text", static_cast<std::uint32_t>(kMaxInputBytes));
  h.scenario_sha256 = c.string("the scenario sha256");
  const std::uint32_t overrides = c.count("the override count", kMaxReplayOverrides);
  for (std::uint32_t i = 0; i < overrides; ++i) h.overrides.push_back(c.string("an override"));
  h.controller = c.string("the controller name");
  h.type = c.string("the controller type");
  h.dof = c.count("dof", kMaxReplayDof);
  if (h.dof == 0) c.fail("dof = 0: expected at least 1");
  h.sample_time = c.get<double>("the sample time");
  h.q0 = c.vector(h.dof, "the initial q");
  h.qdot0 = c.vector(h.dof, "the initial qdot");
  const std::uint32_t signals = c.count("the signal count", kMaxReplaySignals);
  for (std::uint32_t i = 0; i < signals; ++i) h.signal_names.push_back(c.string("a signal name"));
  samples_ = c.get<std::uint64_t>("the sample count");
  const std::uint64_t each = replay_sample_bytes(h.dof);
  if (samples_ > c.left() / each || samples_ * each != c.left())
    c.fail("the header states " + std::to_string(samples_) + " samples of " +
           std::to_string(each) + " bytes, the file has " + std::to_string(c.left()) +
           " bytes after the header" + (samples_ * each > c.left() ? " (truncated)" : ""));
  body_ = c.at();
  for (std::uint64_t k = 0; k < samples_; ++k) {
    const auto status = static_cast<unsigned char>(bytes_[body_ + (k + 1) * each - 1]);
    if (status >= kStatusCount)
      c.fail("sample " + std::to_string(k) + ": status byte " + std::to_string(status) +
             " is not a status");
  }
}

ReplayFile ReplayFile::read(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ScenarioError(path + ": cannot open the replay file");
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw ScenarioError(path + ": cannot read the replay file");
  if (static_cast<std::uint64_t>(size) > kMaxReplayBytes)
    throw ScenarioError(path + ": larger than the limit of " + std::to_string(kMaxReplayBytes) +
                        " bytes");
  in.seekg(0);
  std::string bytes(static_cast<std::size_t>(size), '\0');
  if (!in.read(bytes.data(), size)) throw ScenarioError(path + ": cannot read the replay file");
  return ReplayFile(std::move(bytes), path);
}

ReplaySample ReplayFile::make_sample() const {
  const Eigen::Index n = header_.dof;
  ReplaySample s;
  s.measured = JointState(n);
  s.reference = Reference(n);
  s.tau = Vector::Zero(n);
  return s;
}

void ReplayFile::sample(std::uint64_t k, ReplaySample& out) const {
  const std::size_t n = header_.dof;
  const char* at = bytes_.data() + body_ + k * replay_sample_bytes(n);
  std::memcpy(&out.t, at, 8);
  at += 8;
  for (Vector* v : {&out.measured.q, &out.measured.qdot, &out.reference.q, &out.reference.qdot,
                    &out.reference.qddot, &out.reference.qdddot, &out.tau}) {
    std::memcpy(v->data(), at, 8 * n);
    at += 8 * n;
  }
  out.status = static_cast<Status>(static_cast<unsigned char>(*at));
}

}  // namespace robosmc::app
