#pragma once
// FifoChannel: one direction of the 4G link as the paper observed it on a stable connection
// (Section II-A): every packet is delayed by a draw of its DelayModel, and packets arrive in
// the order they were sent (FIFO queue, no overtaking). Beyond the paper: random loss
// (SetLoss, teleop/link_impairments.h), lost records of a trace, outages. docs/delay.md.
//
// Inputs:  Send(now, packet) at the sender's ticks, `now` non-decreasing.
// Outputs: Receive(now) -> every packet with arrival <= now, in send order (the receiver
//          polls at its ticks, so a packet is delivered at the first tick >= its arrival).
// State:   the queue of packets in flight with their arrival times, the last arrival
//          time, the outage and extra-delay windows, counters.
// Equations, for packet k sent at s_k:
//   d_k = model.Sample(s_k) + sum of the extra delays of the windows containing s_k
//   a_k = max(s_k + d_k, a_{k-1})                         (FIFO: no overtaking)
//   a packet sent inside an outage window is dropped (never delivered);
//   otherwise a packet the loss model or the trace loses is lost (never delivered).
// Windows are half-open [from, to) in send time. The delay model is sampled for every
// packet, dropped ones included, so adding an outage does not change the delays of the
// other packets (same seed, same delays); the loss model likewise decides for every packet.
// The packet carries its own time stamp (StateFrame::capture_time, SteerCommand::send_time,
// PoseCommand::send_time, set by the sender): the receiver knows each packet's delay as
// receive_time - stamp, as in the paper.
#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "common/errors.h"
#include "common/sim_time.h"
#include "teleop/delay.h"
#include "teleop/link_impairments.h"

namespace teleopsim::teleop {

template <class Packet>
class FifoChannel {
 public:
  struct Delivery {
    Packet packet;
    SimTime send_time = 0;
    SimTime arrival_time = 0;  // a_k above (<= the receive time)
  };

  explicit FifoChannel(std::unique_ptr<DelayModel> model) : model_(std::move(model)) {
    TELEOPSIM_CHECK(model_ != nullptr, "FifoChannel needs a delay model");
  }

  // Packets sent in [from, to) are lost (radio link down).
  void AddOutage(SimTime from, SimTime to) {
    TELEOPSIM_CHECK(to >= from, "FifoChannel::AddOutage: to < from");
    outages_.emplace_back(from, to);
  }
  // Packets sent in [from, to) take `extra` longer (congestion, handover).
  void AddExtraDelay(SimTime from, SimTime to, SimTime extra) {
    TELEOPSIM_CHECK(to >= from && extra >= 0, "FifoChannel::AddExtraDelay: bad window");
    extra_.push_back({from, to, extra});
  }

  // Random loss of packets outside outages (nullptr: none).
  void SetLoss(std::unique_ptr<LossModel> loss) { loss_ = std::move(loss); }

  // Returns false if the packet was dropped by an outage or lost.
  bool Send(SimTime now, Packet packet) {
    TELEOPSIM_CHECK(now >= last_send_, "FifoChannel::Send: time went backwards");
    last_send_ = now;
    ++sent_;
    const DelayDraw draw = model_->Draw(now);
    const bool randomly_lost = loss_ != nullptr && loss_->NextLost();
    SimTime delay = draw.delay;
    for (const auto& w : extra_)
      if (now >= w.from && now < w.to) delay += w.extra;
    for (const auto& [from, to] : outages_) {
      if (now >= from && now < to) {
        ++dropped_;
        return false;
      }
    }
    if (draw.lost || randomly_lost) {
      ++lost_;
      return false;
    }
    const SimTime arrival = std::max(now + delay, last_arrival_);
    last_arrival_ = arrival;
    queue_.push_back(Delivery{std::move(packet), now, arrival});
    return true;
  }

  // Every packet arrived by `now`, oldest first, with send and arrival times.
  std::vector<Delivery> ReceiveDeliveries(SimTime now) {
    std::vector<Delivery> out;
    while (!queue_.empty() && queue_.front().arrival_time <= now) {
      out.push_back(std::move(queue_.front()));
      queue_.pop_front();
    }
    delivered_ += out.size();
    return out;
  }

  std::vector<Packet> Receive(SimTime now) {
    std::vector<Packet> out;
    for (auto& d : ReceiveDeliveries(now)) out.push_back(std::move(d.packet));
    return out;
  }

  std::size_t InFlight() const { return queue_.size(); }
  std::uint64_t Sent() const { return sent_; }
  std::uint64_t Dropped() const { return dropped_; }  // in outages
  std::uint64_t Lost() const { return lost_; }        // by the loss model or the trace
  std::uint64_t Delivered() const { return delivered_; }

 private:
  struct ExtraWindow {
    SimTime from, to, extra;
  };
  std::unique_ptr<DelayModel> model_;
  std::unique_ptr<LossModel> loss_;
  std::deque<Delivery> queue_;
  std::vector<std::pair<SimTime, SimTime>> outages_;
  std::vector<ExtraWindow> extra_;
  SimTime last_send_ = std::numeric_limits<SimTime>::min();
  SimTime last_arrival_ = std::numeric_limits<SimTime>::min();
  std::uint64_t sent_ = 0, dropped_ = 0, lost_ = 0, delivered_ = 0;
};

}  // namespace teleopsim::teleop
