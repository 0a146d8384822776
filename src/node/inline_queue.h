// A roscpp callback queue that runs each callback at once, in the thread that delivers the
// message, instead of queueing it for another thread to call.
//
// For a subscriber in the same process as its publisher (two nodelets in one manager): roscpp
// hands an intra-process message to the subscription in the publisher's own thread
// (Publication::publish -> IntraProcessSubscriberLink -> Subscription::handleMessage ->
// CallbackQueueInterface::addCallback), so with this queue the callback runs inside the
// publisher's publish() call: no thread wake-up, no hand-off. For a subscriber fed over TCP it
// runs in roscpp's network thread. Only for short callbacks that take no lock the publisher could
// hold: roscpp calls addCallback() with the subscription's callback mutex held, so a callback must
// not shut down its own subscriber, and the publisher waits for it.
#pragma once

#include <ros/callback_queue_interface.h>
#include <ros/node_handle.h>

#include <boost/bind/bind.hpp>

#include <cstdint>
#include <string>

namespace omni_gait {
namespace node {

class InlineCallbackQueue : public ros::CallbackQueueInterface {
 public:
  /// Calls `callback` now (a subscription's queue: one message per call; TryAgain, which a
  /// subscription answers only for a tracked object that is gone, drops it).
  void addCallback(const ros::CallbackInterfacePtr& callback, uint64_t /*owner_id*/) override {
    if (callback->ready()) callback->call();
  }
  /// Nothing is ever queued.
  void removeByID(uint64_t /*owner_id*/) override {}
};

/// Subscribes `nh` to `topic` (`queue_size` messages) with `object`'s member `callback`, its
/// callbacks served by `queue` (an InlineCallbackQueue, or a node handle's queue), TCP_NODELAY
/// over the network.
template <class M, class T>
ros::Subscriber subscribeVia(ros::NodeHandle& nh, const std::string& topic, std::uint32_t queue_size,
                             void (T::*callback)(const boost::shared_ptr<M const>&), T* object,
                             ros::CallbackQueueInterface* queue) {
  ros::SubscribeOptions ops = ros::SubscribeOptions::create<M>(
      topic, queue_size, boost::bind(callback, object, boost::placeholders::_1), ros::VoidPtr(), queue);
  ops.transport_hints = ros::TransportHints().tcpNoDelay();
  return nh.subscribe(ops);
}

}  // namespace node
}  // namespace omni_gait
