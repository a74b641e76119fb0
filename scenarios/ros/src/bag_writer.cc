#include "bag_writer.h"

#include <ros/message_traits.h>
#include <ros/serialization.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <map>
#include <set>
#include <stdexcept>
#include <string_view>
#include <utility>

#include "messages.h"

namespace rad::ros::detail {
namespace {

// A ROS 1 bag (format 2.0, uncompressed chunks), built in memory and written to the file in one
// go. rosbag's own writer seeks, stats and reads back the file for every message: 4 system calls
// per message, which made a trial 30 % slower on this machine; this costs a few percent. Record
// layouts: the rosbag 2.0 format (op codes 0x02 message, 0x03 bag header, 0x04 index, 0x05
// chunk, 0x06 chunk info, 0x07 connection).
class Bag {
 public:
  template <class M>
  void Write(const std::string& topic, const ::ros::Time& t, const M& m) {
    const std::uint32_t conn = Connection<M>(topic);
    if (chunk_conns_.insert(conn).second) chunk_ += connections_[conn].record;
    const std::uint32_t n = ::ros::serialization::serializationLength(m);
    std::string data(n, '\0');
    ::ros::serialization::OStream stream(reinterpret_cast<std::uint8_t*>(data.data()), n);
    ::ros::serialization::serialize(stream, m);
    Fields header;
    header.Op(0x02);
    header.U32("conn", conn);
    header.Time("time", t);
    index_[conn].push_back({t, static_cast<std::uint32_t>(chunk_.size())});
    AppendRecord(&chunk_, header.bytes, data);
    if (chunk_count_ == 0 || t < chunk_start_) chunk_start_ = t;
    if (chunk_count_ == 0 || t > chunk_end_) chunk_end_ = t;
    ++chunk_count_;
    if (chunk_.size() >= kChunkBytes) FlushChunk();
  }

  void Save(const std::string& file) {
    FlushChunk();
    std::string tail;
    for (const Conn& c : connections_) tail += c.record;
    for (const ChunkInfo& info : chunks_) {
      Fields header;
      header.Op(0x06);
      header.U32("ver", 1);
      header.U64("chunk_pos", info.pos);
      header.Time("start_time", info.start);
      header.Time("end_time", info.end);
      header.U32("count", static_cast<std::uint32_t>(info.counts.size()));
      std::string data;
      for (const auto& [conn, count] : info.counts) {
        PutU32(&data, conn);
        PutU32(&data, count);
      }
      AppendRecord(&tail, header.bytes, data);
    }
    Fields header;
    header.Op(0x03);
    header.U64("index_pos", kMagic.size() + kBagHeaderBytes + body_.size());
    header.U32("conn_count", static_cast<std::uint32_t>(connections_.size()));
    header.U32("chunk_count", static_cast<std::uint32_t>(chunks_.size()));
    std::string head(kMagic);
    // The bag header record is padded to 4,096 bytes so that a writer can rewrite it in place.
    AppendRecord(&head, header.bytes, std::string(kBagHeaderBytes - 8 - header.bytes.size(), ' '));
    std::FILE* f = std::fopen(file.c_str(), "wb");
    if (f == nullptr) throw std::runtime_error(std::strerror(errno));
    const bool ok = std::fwrite(head.data(), 1, head.size(), f) == head.size() &&
                    std::fwrite(body_.data(), 1, body_.size(), f) == body_.size() &&
                    std::fwrite(tail.data(), 1, tail.size(), f) == tail.size();
    const bool closed = std::fclose(f) == 0;
    if (!ok || !closed) throw std::runtime_error("write failed (disk full?)");
  }

 private:
  static constexpr std::size_t kChunkBytes = 768 * 1024;  // rosbag's default chunk threshold
  static constexpr std::size_t kBagHeaderBytes = 4096;
  static constexpr std::string_view kMagic = "#ROSBAG V2.0\n";

  static void PutU32(std::string* out, std::uint32_t v) {
    char b[4];
    std::memcpy(b, &v, 4);  // little-endian, as the format and this machine are
    out->append(b, 4);
  }

  struct Fields {
    std::string bytes;
    void Field(const std::string& name, const std::string& value) {
      PutU32(&bytes, static_cast<std::uint32_t>(name.size() + 1 + value.size()));
      bytes += name;
      bytes += '=';
      bytes += value;
    }
    void Op(std::uint8_t op) { Field("op", std::string(1, static_cast<char>(op))); }
    void U32(const std::string& name, std::uint32_t v) {
      std::string b;
      PutU32(&b, v);
      Field(name, b);
    }
    void U64(const std::string& name, std::uint64_t v) {
      std::string b(8, '\0');
      std::memcpy(b.data(), &v, 8);
      Field(name, b);
    }
    void Time(const std::string& name, const ::ros::Time& t) {
      std::string b;
      PutU32(&b, t.sec);
      PutU32(&b, t.nsec);
      Field(name, b);
    }
  };

  static void AppendRecord(std::string* out, const std::string& header, const std::string& data) {
    PutU32(out, static_cast<std::uint32_t>(header.size()));
    *out += header;
    PutU32(out, static_cast<std::uint32_t>(data.size()));
    *out += data;
  }

  struct Conn {
    std::string record;  // the connection record, as written in chunks and in the index
  };
  struct IndexEntry {
    ::ros::Time time;
    std::uint32_t offset;  // in the chunk's data
  };
  struct ChunkInfo {
    std::uint64_t pos = 0;
    ::ros::Time start, end;
    std::map<std::uint32_t, std::uint32_t> counts;  // connection -> messages
  };

  template <class M>
  std::uint32_t Connection(const std::string& topic) {
    const auto it = topics_.find(topic);
    if (it != topics_.end()) return it->second;
    const auto id = static_cast<std::uint32_t>(connections_.size());
    Fields header;
    header.Op(0x07);
    header.U32("conn", id);
    header.Field("topic", topic);
    Fields data;
    data.Field("topic", topic);
    data.Field("type", ::ros::message_traits::DataType<M>::value());
    data.Field("md5sum", ::ros::message_traits::MD5Sum<M>::value());
    data.Field("message_definition", ::ros::message_traits::Definition<M>::value());
    Conn c;
    AppendRecord(&c.record, header.bytes, data.bytes);
    connections_.push_back(std::move(c));
    topics_[topic] = id;
    return id;
  }

  void FlushChunk() {
    if (chunk_count_ == 0) return;
    ChunkInfo info;
    info.pos = kMagic.size() + kBagHeaderBytes + body_.size();
    info.start = chunk_start_;
    info.end = chunk_end_;
    Fields header;
    header.Op(0x05);
    header.Field("compression", "none");
    header.U32("size", static_cast<std::uint32_t>(chunk_.size()));
    AppendRecord(&body_, header.bytes, chunk_);
    for (const auto& [conn, entries] : index_) {
      Fields ih;
      ih.Op(0x04);
      ih.U32("ver", 1);
      ih.U32("conn", conn);
      ih.U32("count", static_cast<std::uint32_t>(entries.size()));
      std::string data;
      for (const IndexEntry& e : entries) {
        PutU32(&data, e.time.sec);
        PutU32(&data, e.time.nsec);
        PutU32(&data, e.offset);
      }
      AppendRecord(&body_, ih.bytes, data);
      info.counts[conn] = static_cast<std::uint32_t>(entries.size());
    }
    chunks_.push_back(std::move(info));
    chunk_.clear();
    chunk_conns_.clear();
    index_.clear();
    chunk_count_ = 0;
  }

  std::string body_;  // chunks and their indexes, after the bag header
  std::vector<Conn> connections_;
  std::map<std::string, std::uint32_t> topics_;
  std::vector<ChunkInfo> chunks_;
  std::string chunk_;  // the open chunk's data
  std::set<std::uint32_t> chunk_conns_;
  std::map<std::uint32_t, std::vector<IndexEntry>> index_;
  ::ros::Time chunk_start_, chunk_end_;
  std::uint32_t chunk_count_ = 0;
};

void WriteSample(Bag& bag, const BagLayout& layout, const BagSample& s) {
  const ::ros::Time t = Stamp(s.time_s);
  const SampleMessages m = ToMessages(layout, s, t);
  bag.Write("/joint_states", t, m.joints);
  bag.Write("/rad/wrench_estimate", t, m.wrench);
  for (std::size_t r = 0; r < m.person.size(); ++r) {
    bag.Write("/rad/person_force/" + layout.regions[r], t, m.person[r]);
  }
  if (m.has_keypoints) bag.Write("/rad/keypoints", t, m.keypoints);
  bag.Write("/tf", t, m.tf);
  bag.Write("/rad/controller_state", t, m.state);
}

}  // namespace

void WriteBag(const std::string& file, const BagLayout& layout,
              const std::vector<BagSample>& samples, const std::vector<BagText>& texts) {
  try {
    Bag bag;
    // In time order across topics, as a recorder would have written them.
    std::size_t k = 0;
    const auto text = [&](const BagText& x) {
      std_msgs::String m;
      m.data = x.json;
      bag.Write(x.topic, Stamp(x.time_s), m);
    };
    for (const BagSample& s : samples) {
      for (; k < texts.size() && texts[k].time_s <= s.time_s; ++k) text(texts[k]);
      WriteSample(bag, layout, s);
    }
    for (; k < texts.size(); ++k) text(texts[k]);
    bag.Save(file);
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": cannot write the bag: " + e.what());
  }
}

}  // namespace rad::ros::detail
