// Corrupted bags must be refused with InputError naming the file, never crash librosbag (issue 11).
// Each bag is written by the test (uncompressed, so every byte reaches the record parser) and then
// mutated: the fields librosbag trusts (record and field lengths, index offsets, index_pos, counts),
// and a sweep of single-byte changes at seeded positions.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>

#include "obscal/io/bag_reader.h"
#include "obscal/io/bag_validation.h"
#include "unique_temp_path.h"

namespace obscal::io {
namespace {

const std::string kTopic = "/odom";

std::string writeValidBag(const std::string& name, rosbag::compression::CompressionType compression) {
  const std::string path = test::uniqueTempPath(name);
  rosbag::Bag bag(path, rosbag::bagmode::Write);
  bag.setCompression(compression);
  bag.setChunkThreshold(4096);  // several chunks, so index and chunk-info records repeat
  for (int k = 0; k < 200; ++k) {
    nav_msgs::Odometry odom;
    odom.header.stamp = ros::Time(100, 0) + ros::Duration(0.01 * k);
    odom.header.frame_id = "odom";
    odom.child_frame_id = "base_link";
    odom.pose.pose.position.x = 0.01 * k;
    odom.pose.pose.orientation.w = 1.0;
    bag.write(kTopic, odom.header.stamp, odom);
  }
  bag.close();
  return path;
}

std::string readAll(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

void writeAll(const std::string& path, const std::string& bytes) { std::ofstream(path, std::ios::binary) << bytes; }

std::uint32_t le32(const std::string& b, std::size_t p) {
  std::uint32_t v = 0;
  std::memcpy(&v, b.data() + p, 4);
  return v;
}
void put32(std::string& b, std::size_t p, std::uint32_t v) { std::memcpy(&b[p], &v, 4); }

struct RecordPos {
  std::size_t begin, header_begin, header_length, data_begin, data_length;
  unsigned char op;
};

// The records of [begin, end) of `b` (the test's own, trusted bag).
std::vector<RecordPos> recordsOf(const std::string& b, std::size_t begin, std::size_t end) {
  std::vector<RecordPos> out;
  for (std::size_t p = begin; p < end;) {
    RecordPos r{};
    r.begin = p;
    r.header_length = le32(b, p);
    r.header_begin = p + 4;
    r.data_length = le32(b, p + 4 + r.header_length);
    r.data_begin = p + 8 + r.header_length;
    const std::size_t op = b.find("op=", r.header_begin);
    r.op = static_cast<unsigned char>(b[op + 3]);
    out.push_back(r);
    p = r.data_begin + r.data_length;
  }
  return out;
}

// Returns the InputError message, "" if the read succeeded; any other exception fails the test.
std::string readOutcome(const std::string& path) {
  try {
    readBagPoses(path, kTopic);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

class BagCorruptionTest : public ::testing::Test {
 protected:
  void SetUp() override {
    valid_path_ = writeValidBag("obscal_corruption_valid.bag", rosbag::compression::Uncompressed);
    bytes_ = readAll(valid_path_);
    path_ = test::uniqueTempPath("corrupted.bag");
    records_ = recordsOf(bytes_, 13, bytes_.size());
  }
  void TearDown() override {
    std::remove(valid_path_.c_str());
    std::remove(path_.c_str());
  }
  const RecordPos& first(unsigned char op) const {
    for (const RecordPos& r : records_) {
      if (r.op == op) return r;
    }
    throw std::logic_error("no record of that op");
  }
  // Writes the mutated bytes and expects an InputError naming the file and `needle`.
  void expectRefused(const std::string& mutated, const std::string& needle) {
    writeAll(path_, mutated);
    const std::string msg = readOutcome(path_);
    ASSERT_FALSE(msg.empty()) << "the corrupted bag was read without complaint";
    EXPECT_NE(msg.find(path_), std::string::npos) << msg;
    EXPECT_NE(msg.find(needle), std::string::npos) << msg;
    EXPECT_EQ(readOutcome(path_), msg) << "the verdict must be the same on a rerun";
  }

  std::string valid_path_, path_, bytes_;
  std::vector<RecordPos> records_;
};

TEST_F(BagCorruptionTest, ValidBagPassesAndReadsEveryMessage) {
  EXPECT_NO_THROW(validateBagStructure(valid_path_));
  EXPECT_EQ(readBagPoses(valid_path_, kTopic).size(), 200u);
  ASSERT_GE(std::count_if(records_.begin(), records_.end(), [](const RecordPos& r) { return r.op == 0x05; }), 3);
}

TEST_F(BagCorruptionTest, RecordHeaderLengthPastTheEndIsRefused) {
  std::string b = bytes_;
  put32(b, first(0x05).begin, 0x7ffffff0u);
  expectRefused(b, "record header length");
}

TEST_F(BagCorruptionTest, HeaderFieldLengthPastItsHeaderIsRefused) {
  std::string b = bytes_;
  put32(b, first(0x05).header_begin, 0x00ffffffu);  // the first field of the chunk's header
  expectRefused(b, "field length");
}

TEST_F(BagCorruptionTest, MessageDataLengthPastItsChunkIsRefused) {
  // librosbag copies a message out of the chunk buffer without checking its length.
  const RecordPos& chunk = first(0x05);
  std::string b = bytes_;
  const std::vector<RecordPos> inner = recordsOf(b, chunk.data_begin, chunk.data_begin + chunk.data_length);
  const auto message = std::find_if(inner.begin(), inner.end(), [](const RecordPos& r) { return r.op == 0x02; });
  ASSERT_NE(message, inner.end());
  put32(b, message->header_begin + message->header_length, 335000u);
  expectRefused(b, "of the chunk at byte " + std::to_string(chunk.begin));
}

TEST_F(BagCorruptionTest, IndexOffsetOutsideItsChunkIsRefused) {
  const RecordPos& index = first(0x04);
  std::string b = bytes_;
  put32(b, index.data_begin + 8, 0x00fffff0u);  // the first entry's offset into the chunk
  expectRefused(b, "index entry offset");
}

TEST_F(BagCorruptionTest, IndexPosAndCountsThatDoNotMatchAreRefused) {
  const RecordPos& header = records_.front();
  ASSERT_EQ(header.op, 0x03);
  const std::size_t index_pos_field = bytes_.find("index_pos=", header.header_begin) + 10;
  std::string b = bytes_;
  put32(b, index_pos_field, le32(b, index_pos_field) + 3);
  expectRefused(b, "index_pos");
  b = bytes_;
  const std::size_t conn_count_field = bytes_.find("conn_count=", header.header_begin) + 11;
  put32(b, conn_count_field, 1000);
  expectRefused(b, "connection record");
}

// A bag recorded with another definition of nav_msgs/Odometry (another md5sum in its connection
// records): rosbag gives no message for it, and each message is refused, naming it and why (the fuzz
// finding: librosbag's null message was dereferenced).
TEST_F(BagCorruptionTest, MessagesOfAnotherDefinitionOfTheirTypeAreRefused) {
  const std::string md5 = ros::message_traits::md5sum<nav_msgs::Odometry>();
  std::string b = bytes_;
  int replaced = 0;
  for (std::size_t p = b.find(md5); p != std::string::npos; p = b.find(md5, p + 1)) {
    b[p] = b[p] == '0' ? '1' : '0';
    ++replaced;
  }
  ASSERT_GE(replaced, 2) << "the connection record is in a chunk and in the index";
  expectRefused(b, "message 1: recorded with another definition of nav_msgs/Odometry");
  BagReadOptions skipping;
  skipping.read.skip_invalid_lines = true;
  try {
    readBagPoses(path_, kTopic, skipping);
    ADD_FAILURE() << "a topic without one readable message was read";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path_), std::string::npos) << e.what();
  }
}

TEST_F(BagCorruptionTest, SingleByteMutationsNeverCrashAndGiveTheSameVerdictTwice) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> position(0, bytes_.size() - 1);
  std::uniform_int_distribution<int> value(0, 255);
  int refused = 0;
  for (int k = 0; k < 1000; ++k) {
    std::string b = bytes_;
    const std::size_t p = position(rng);
    b[p] = static_cast<char>(b[p] ^ static_cast<char>(1 + value(rng) % 255));
    writeAll(path_, b);
    const std::string first_verdict = readOutcome(path_);
    if (!first_verdict.empty()) {
      ++refused;
      EXPECT_NE(first_verdict.find(path_), std::string::npos) << first_verdict;
    }
    ASSERT_EQ(readOutcome(path_), first_verdict) << "byte " << p;
  }
  EXPECT_GT(refused, 0);
}

TEST(BagCompressedCorruptionTest, DamagedCompressedChunksAreRefused) {
  for (const auto compression : {rosbag::compression::BZ2, rosbag::compression::LZ4}) {
    const std::string valid = writeValidBag("obscal_compressed.bag", compression);
    EXPECT_EQ(readBagPoses(valid, kTopic).size(), 200u);
    std::string b = readAll(valid);
    const std::vector<RecordPos> records = recordsOf(b, 13, b.size());
    const auto chunk = std::find_if(records.begin(), records.end(), [](const RecordPos& r) { return r.op == 0x05; });
    ASSERT_NE(chunk, records.end());
    for (std::size_t k = 0; k < 16; ++k) b[chunk->data_begin + chunk->data_length / 2 + k] ^= 0x5a;
    const std::string damaged = test::uniqueTempPath("compressed_damaged.bag");
    writeAll(damaged, b);
    const std::string msg = readOutcome(damaged);
    // bz2 carries a CRC, so the damage is always found; lz4 may decompress to other, well-formed
    // records, which are then read (bounded) or refused, but never crash.
    if (compression == rosbag::compression::BZ2) {
      EXPECT_NE(msg.find("does not decompress"), std::string::npos) << msg;
    }
    if (!msg.empty()) {
      EXPECT_NE(msg.find(damaged), std::string::npos) << msg;
    }
    EXPECT_EQ(readOutcome(damaged), msg);
    std::remove(valid.c_str());
    std::remove(damaged.c_str());
  }
}

TEST(BagValidationTest, DirectoryIsNamedAsADirectory) {
  const std::string msg = readOutcome(::testing::TempDir());
  EXPECT_NE(msg.find("is a directory"), std::string::npos) << msg;
}

}  // namespace
}  // namespace obscal::io
