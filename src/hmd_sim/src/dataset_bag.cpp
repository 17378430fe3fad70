#include "hmd_sim/dataset_bag.h"

#include <hmd_msgs/TrajectoryV1.h>
#include <ros/init.h>
#include <rosbag/bag.h>
#include <rosbag/view.h>
#include <unistd.h>

#include <filesystem>

namespace hmd_sim {
namespace {

// Programs that are not nodes must initialise ROS time before rosbag stamps anything; inside a
// node this would override use_sim_time, so leave it to ros::init there.
void ensureRosTime() {
  if (!ros::isInitialized()) ros::Time::init();
}

}  // namespace

hmd_msgs::Trajectory toMessage(const TrajectoryRecord& record) {
  hmd_msgs::Trajectory msg;
  msg.scene = record.scene;
  msg.id = record.id;
  msg.length = static_cast<uint32_t>(record.length());
  msg.obs_dim = static_cast<uint32_t>(record.obs_dim);
  msg.action_dim = static_cast<uint32_t>(record.action_dim);
  msg.observations = record.observations;
  msg.actions = record.actions;
  msg.rewards = record.rewards;
  msg.goal = record.goal;
  msg.source = static_cast<uint8_t>(record.source);
  msg.round = record.round;
  msg.parent_ids = record.parent_ids;
  msg.seed = record.seed;
  msg.terminated = record.terminated;
  msg.truncated = record.truncated;
  msg.state_dim = static_cast<uint32_t>(record.state_dim);
  msg.states = record.states;
  msg.episode_id = record.episode_id;
  msg.episode_offset = record.episode_offset;
  return msg;
}

TrajectoryRecord fromMessage(const hmd_msgs::Trajectory& msg) {
  TrajectoryRecord record;
  record.scene = msg.scene;
  record.id = msg.id;
  record.obs_dim = static_cast<int>(msg.obs_dim);
  record.action_dim = static_cast<int>(msg.action_dim);
  record.observations = msg.observations;
  record.actions = msg.actions;
  record.rewards = msg.rewards;
  record.goal = msg.goal;
  record.source = static_cast<TrajectorySource>(msg.source);
  record.round = msg.round;
  record.parent_ids = msg.parent_ids;
  record.seed = msg.seed;
  record.terminated = msg.terminated;
  record.truncated = msg.truncated;
  record.state_dim = static_cast<int>(msg.state_dim);
  record.states = msg.states;
  record.episode_id = msg.episode_id;
  record.episode_offset = msg.episode_offset;
  return record;
}

TrajectoryRecord fromLegacyMessage(const hmd_msgs::TrajectoryV1& msg) {
  hmd_msgs::Trajectory current;
  current.scene = msg.scene;
  current.id = msg.id;
  current.length = msg.length;
  current.obs_dim = msg.obs_dim;
  current.action_dim = msg.action_dim;
  current.observations = msg.observations;
  current.actions = msg.actions;
  current.rewards = msg.rewards;
  current.goal = msg.goal;
  current.source = msg.source;
  current.round = msg.round;
  current.parent_ids = msg.parent_ids;
  current.seed = msg.seed;
  // Every V1 bag holds Maze2D data: no terminations, the time limit never recorded, the
  // observation is the full state, no segments.
  return fromMessage(current);
}

void writeDatasetBag(const std::string& path, const std::vector<TrajectoryRecord>& records) {
  ensureRosTime();
  const std::filesystem::path target(path);
  std::filesystem::path tmp = target;
  tmp += "." + std::to_string(::getpid()) + ".tmp";
  try {
    for (size_t i = 0; i < records.size(); ++i) {
      validateRecord(records[i], path + ": trajectory " + std::to_string(i));
    }
    rosbag::Bag bag;
    bag.open(tmp.string(), rosbag::bagmode::Write);
    bag.setCompression(rosbag::compression::LZ4);
    bag.setChunkThreshold(4 * 1024 * 1024);
    for (size_t i = 0; i < records.size(); ++i) {
      const ros::Time stamp(1, 0);
      bag.write(kTrajectoryTopic, stamp + ros::Duration(0, 1000000) * static_cast<double>(i),
                toMessage(records[i]));
    }
    bag.close();
    std::filesystem::rename(tmp, target);
  } catch (const std::exception& e) {
    std::error_code ignored;
    std::filesystem::remove(tmp, ignored);
    throw DatasetError(path + ": could not write the dataset bag: " + e.what());
  }
}

std::vector<TrajectoryRecord> readDatasetBag(const std::string& path) {
  ensureRosTime();
  if (!std::filesystem::exists(path)) throw DatasetError(path + ": no such dataset bag");
  std::vector<TrajectoryRecord> records;
  size_t index = 0;
  try {
    rosbag::Bag bag(path, rosbag::bagmode::Read);
    rosbag::View view(bag, rosbag::TopicQuery(std::vector<std::string>{kTrajectoryTopic}));
    if (view.size() == 0) {
      throw DatasetError(path + ": holds no hmd_msgs/Trajectory messages on " +
                         std::string(kTrajectoryTopic));
    }
    for (const rosbag::MessageInstance& instance : view) {
      TrajectoryRecord record;
      uint32_t stated_length = 0;
      if (const auto msg = instance.instantiate<hmd_msgs::Trajectory>()) {
        record = fromMessage(*msg);
        stated_length = msg->length;
      } else if (const auto legacy = instance.instantiate<hmd_msgs::TrajectoryV1>()) {
        record = fromLegacyMessage(*legacy);
        stated_length = legacy->length;
      } else {
        throw DatasetError(path + ": message " + std::to_string(index) + " on " + kTrajectoryTopic +
                           " is a " + instance.getDataType() + " (md5 " + instance.getMD5Sum() +
                           "), expected hmd_msgs/Trajectory");
      }
      validateRecord(record, path + ": trajectory " + std::to_string(index));
      if (stated_length != static_cast<uint32_t>(record.length())) {
        throw DatasetError(path + ": trajectory " + std::to_string(index) + " says length " +
                           std::to_string(stated_length) + " but holds " +
                           std::to_string(record.length()) + " rewards");
      }
      records.push_back(std::move(record));
      ++index;
    }
  } catch (const DatasetError&) {
    throw;
  } catch (const std::exception& e) {
    throw DatasetError(path + ": unreadable or truncated dataset bag (at message " +
                       std::to_string(index) + "): " + e.what());
  }
  return records;
}

}  // namespace hmd_sim
