// One master per remote, one remote per master: the binding rules of both sides.
#include "teleop/net/session_binding.h"

#include <sys/random.h>
#include <time.h>
#include <unistd.h>

#include <atomic>

namespace teleop::net {

namespace {
// Serial-number comparison (RFC 1982): epochs start at a random salt and may wrap.
bool older(std::uint32_t a, std::uint32_t b) { return static_cast<std::int32_t>(a - b) < 0; }
}  // namespace

MasterBinding::Verdict MasterBinding::reject(const MasterOffer& m) noexcept {
  rejected_ = m.session;
  ++rejected_count_;
  return Verdict::kRejected;
}

MasterBinding::Verdict MasterBinding::offer(std::int64_t tick, const MasterOffer& m) noexcept {
  if (m.session.id == 0 || (m.target != 0 && m.target != own_) ||
      m.request > MasterRequest::kRelease)
    return reject(m);
  const bool is_command = m.request == MasterRequest::kCommand;
  if (is_command && m.seq == 0) return reject(m);  // malformed: commands count from 1
  const auto bind = [&] {
    bound_ = m.session;
    released_ = false;
    last_seq_ = m.seq;
    last_engage_ = m.engage_epoch;
    have_engage_ = is_command;
    last_tick_ = tick;
    return Verdict::kBound;
  };
  if (bound_.id == 0) {
    if (m.request == MasterRequest::kRelease) return Verdict::kKeep;
    // The session served last may not come back with old packets (a replay after its release
    // would otherwise re-bind the free remote), nor at all once it released the remote; after
    // a disconnect it may, with newer commands.
    if (m.session.id == last_.id &&
        (older(m.session.epoch, last_.epoch) ||
         (m.session.epoch == last_.epoch &&
          (released_ ||
           (is_command &&
            (m.seq <= last_seq_ || (have_engage_ && older(m.engage_epoch, last_engage_)))))))) {
      ++replayed_count_;
      return Verdict::kReplayed;
    }
    return bind();
  }
  if (m.session.id != bound_.id) return reject(m);
  if (m.session.epoch != bound_.epoch) {
    if (older(m.session.epoch, bound_.epoch)) {
      ++replayed_count_;
      return Verdict::kReplayed;
    }
    // A newer session of the bound station (a GUI Reset, Apply) replaces the old one with its
    // first command: the GUI makes a session before it knows it will run it, and one it drops
    // only joined (and released) without ever commanding.
    if (!is_command) {
      if (m.request == MasterRequest::kJoin) last_tick_ = tick;
      return Verdict::kKeep;
    }
    return bind();
  }
  switch (m.request) {
    case MasterRequest::kRelease:
      if (m.seq < last_seq_) break;  // a release older than the newest command: a replay
      last_ = bound_;
      bound_ = {};
      released_ = true;
      return Verdict::kReleased;
    case MasterRequest::kJoin:
      last_tick_ = tick;
      return Verdict::kKeep;
    case MasterRequest::kCommand:
      if (m.seq <= last_seq_ || (have_engage_ && older(m.engage_epoch, last_engage_))) break;
      last_seq_ = m.seq;
      last_engage_ = m.engage_epoch;
      have_engage_ = true;
      last_tick_ = tick;
      return Verdict::kAccept;
  }
  ++replayed_count_;
  return Verdict::kReplayed;
}

bool MasterBinding::expire(std::int64_t tick) noexcept {
  if (bound_.id == 0 || tick - last_tick_ <= disconnect_ticks_) return false;
  last_ = bound_;
  bound_ = {};
  return true;
}

RemoteBinding::Verdict RemoteBinding::offer(std::int64_t tick, const RemoteOffer& r) noexcept {
  // Serving this station is enough: a newer session of it (a GUI Reset) takes the remote over
  // with its first command, until then the remote still serves the older one.
  if (r.remote_id != 0 && r.serving.id == own_.id) {
    if (r.remote_id == remote_) {
      if (r.seq <= last_seq_) {
        ++replayed_count_;
        return Verdict::kReplayed;
      }
      last_seq_ = r.seq;
      last_tick_ = tick;
      return Verdict::kAccept;
    }
    if (target(tick) == 0) {  // none yet, or the bound one was declared disconnected
      remote_ = r.remote_id;
      last_seq_ = r.seq;
      last_tick_ = tick;
      return Verdict::kBound;
    }
  } else if (remote_ == 0 && r.serving.id != 0 && r.rejected.id == own_.id) {
    return Verdict::kBusy;
  }
  ++foreign_count_;
  return Verdict::kForeign;
}

std::uint64_t RemoteBinding::target(std::int64_t tick) const noexcept {
  return remote_ != 0 && tick - last_tick_ <= disconnect_ticks_ ? remote_ : 0;
}

std::uint64_t random_id() noexcept {
  std::uint64_t id = 0;
  while (id == 0) {
    if (getrandom(&id, sizeof id, 0) != static_cast<ssize_t>(sizeof id)) {
      // No entropy source (never seen on Linux): the clock and the pid still differ per process.
      timespec ts{};
      clock_gettime(CLOCK_REALTIME, &ts);
      id = (static_cast<std::uint64_t>(ts.tv_nsec) << 20) ^ static_cast<std::uint64_t>(ts.tv_sec) ^
           (static_cast<std::uint64_t>(getpid()) << 44);
    }
  }
  return id;
}

std::uint64_t station_id() noexcept {
  static const std::uint64_t id = random_id();
  return id;
}

std::uint32_t next_session_epoch() noexcept {
  static std::atomic<std::uint32_t> epoch{0};
  return epoch.fetch_add(1, std::memory_order_relaxed) + 1;
}

}  // namespace teleop::net
