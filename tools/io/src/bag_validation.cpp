#include "obscal/io/bag_validation.h"

#include <bzlib.h>
#include <fcntl.h>
#include <roslz4/lz4s.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <algorithm>
#include <cstring>
#include <map>
#include <mutex>
#include <set>
#include <string>
#include <tuple>
#include <vector>

#include "obscal/io/input_error.h"

namespace obscal::io {
namespace {

constexpr unsigned char kOpMessageData = 0x02;
constexpr unsigned char kOpFileHeader = 0x03;
constexpr unsigned char kOpIndexData = 0x04;
constexpr unsigned char kOpChunk = 0x05;
constexpr unsigned char kOpChunkInfo = 0x06;
constexpr unsigned char kOpConnection = 0x07;
constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicLength = sizeof(kMagic) - 1;
// A chunk larger than this (decompressed) is refused rather than allocated: rosbag writes 768 kB.
constexpr std::uint64_t kMaxChunkSize = 1ull << 31;

// A read-only view of the whole file.
class MappedFile {
 public:
  explicit MappedFile(const std::string& path) : path_(path) {
    struct stat st {};
    if (::stat(path.c_str(), &st) != 0) {
      throw InputError(path, 0, std::string("cannot open as a ROS 1 bag: ") + std::strerror(errno));
    }
    if (S_ISDIR(st.st_mode)) throw InputError(path, 0, "is a directory, not a ROS 1 bag");
    if (!S_ISREG(st.st_mode)) throw InputError(path, 0, "is not a regular file");
    size_ = static_cast<std::size_t>(st.st_size);
    key_ = std::make_tuple(st.st_dev, st.st_ino, st.st_size, st.st_mtim.tv_sec, st.st_mtim.tv_nsec);
    if (size_ == 0) throw InputError(path, 0, "is empty, not a ROS 1 bag");
    const int fd = ::open(path.c_str(), O_RDONLY);
    if (fd < 0) throw InputError(path, 0, std::string("cannot open as a ROS 1 bag: ") + std::strerror(errno));
    void* data = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    ::close(fd);
    if (data == MAP_FAILED) throw InputError(path, 0, std::string("cannot read: ") + std::strerror(errno));
    data_ = static_cast<const unsigned char*>(data);
  }
  ~MappedFile() { ::munmap(const_cast<unsigned char*>(data_), size_); }
  MappedFile(const MappedFile&) = delete;
  MappedFile& operator=(const MappedFile&) = delete;

  const unsigned char* data() const { return data_; }
  std::size_t size() const { return size_; }
  using Key = std::tuple<dev_t, ino_t, off_t, time_t, long>;
  const Key& key() const { return key_; }

 private:
  std::string path_;
  const unsigned char* data_ = nullptr;
  std::size_t size_ = 0;
  Key key_;
};

using Fields = std::map<std::string, std::string>;

struct Record {
  std::uint64_t begin = 0;  // offset of the header length
  Fields header;
  unsigned char op = 0;
  std::uint64_t data_begin = 0;
  std::uint32_t data_length = 0;
  std::uint64_t end = 0;  // first byte after the record
};

std::uint32_t le32(const unsigned char* p) {
  return static_cast<std::uint32_t>(p[0]) | static_cast<std::uint32_t>(p[1]) << 8 |
         static_cast<std::uint32_t>(p[2]) << 16 | static_cast<std::uint32_t>(p[3]) << 24;
}
std::uint64_t le64(const unsigned char* p) {
  return static_cast<std::uint64_t>(le32(p)) | static_cast<std::uint64_t>(le32(p + 4)) << 32;
}

// Validates records within one buffer (the file, or a decompressed chunk); `base` is added to
// offsets in messages so that they name the byte in the file (or in the chunk).
class Walker {
 public:
  Walker(const std::string& path, const unsigned char* data, std::uint64_t size, std::string where)
      : path_(path), data_(data), size_(size), where_(std::move(where)) {}

  [[noreturn]] void fail(std::uint64_t offset, const std::string& what) const {
    throw InputError(path_, 0, "corrupted ROS bag: " + what + " at byte " + std::to_string(offset) + where_);
  }

  // Parses a length-prefixed field list "len name=value ..." filling exactly [begin, begin + length).
  Fields fields(std::uint64_t begin, std::uint64_t length, const char* what) const {
    Fields out;
    std::uint64_t p = begin;
    const std::uint64_t end = begin + length;
    while (p < end) {
      if (end - p < 4) fail(p, std::string(what) + ": truncated field length");
      const std::uint32_t field_length = le32(data_ + p);
      p += 4;
      if (field_length > end - p) fail(p - 4, std::string(what) + ": field length " + std::to_string(field_length) + " runs past its end");
      const unsigned char* f = data_ + p;
      const void* eq = std::memchr(f, '=', field_length);
      if (eq == nullptr) fail(p, std::string(what) + ": field without '='");
      const std::size_t name_length = static_cast<std::size_t>(static_cast<const unsigned char*>(eq) - f);
      std::string name(reinterpret_cast<const char*>(f), name_length);
      out[name] = std::string(reinterpret_cast<const char*>(f) + name_length + 1, field_length - name_length - 1);
      p += field_length;
    }
    return out;
  }

  Record record(std::uint64_t begin) const {
    Record r;
    r.begin = begin;
    if (size_ - begin < 4) fail(begin, "truncated record header length");
    const std::uint32_t header_length = le32(data_ + begin);
    if (header_length > size_ - begin - 4) fail(begin, "record header length " + std::to_string(header_length) + " runs past the end");
    r.header = fields(begin + 4, header_length, "record header");
    const std::uint64_t data_length_at = begin + 4 + header_length;
    if (size_ - data_length_at < 4) fail(data_length_at, "truncated record data length");
    r.data_length = le32(data_ + data_length_at);
    r.data_begin = data_length_at + 4;
    if (r.data_length > size_ - r.data_begin) fail(data_length_at, "record data length " + std::to_string(r.data_length) + " runs past the end");
    r.end = r.data_begin + r.data_length;
    const auto op = r.header.find("op");
    if (op == r.header.end() || op->second.size() != 1) fail(begin, "record without a one-byte 'op' field");
    r.op = static_cast<unsigned char>(op->second[0]);
    return r;
  }

  // Requires a header field of exactly `bytes` bytes (0: any length) and returns it.
  const std::string& need(const Record& r, const std::string& name, std::size_t bytes) const {
    const auto it = r.header.find(name);
    if (it == r.header.end()) fail(r.begin, "record (op " + std::to_string(r.op) + ") lacks the '" + name + "' field");
    if (bytes != 0 && it->second.size() != bytes) {
      fail(r.begin, "field '" + name + "' has " + std::to_string(it->second.size()) + " bytes, expected " + std::to_string(bytes));
    }
    return it->second;
  }
  std::uint32_t need32(const Record& r, const std::string& name) const {
    return le32(reinterpret_cast<const unsigned char*>(need(r, name, 4).data()));
  }
  std::uint64_t need64(const Record& r, const std::string& name) const {
    return le64(reinterpret_cast<const unsigned char*>(need(r, name, 8).data()));
  }

  const unsigned char* data() const { return data_; }
  std::uint64_t size() const { return size_; }

 private:
  const std::string& path_;
  const unsigned char* data_;
  std::uint64_t size_;
  std::string where_;
};

struct Chunk {
  std::vector<unsigned char> decompressed;  // empty for compression "none"
  // Message data records in the chunk: offset in the (decompressed) chunk -> connection id.
  std::map<std::uint32_t, std::uint32_t> messages;
};

void validateConnection(const Walker& w, const Record& r, std::set<std::uint32_t>& connections) {
  connections.insert(w.need32(r, "conn"));
  w.need(r, "topic", 0);
  const Fields header = w.fields(r.data_begin, r.data_length, "connection header");
  for (const char* name : {"type", "md5sum"}) {
    if (header.find(name) == header.end()) w.fail(r.begin, std::string("connection header lacks '") + name + "'");
  }
}

Chunk readChunk(const std::string& path, const Walker& file, const Record& r) {
  const std::string& compression = file.need(r, "compression", 0);
  const std::uint32_t size = file.need32(r, "size");
  Chunk chunk;
  const unsigned char* data = file.data() + r.data_begin;
  if (compression == "none") {
    if (size != r.data_length) file.fail(r.begin, "uncompressed chunk size " + std::to_string(size) + " differs from its data length " + std::to_string(r.data_length));
  } else if (compression == "bz2" || compression == "lz4") {
    if (size > kMaxChunkSize) file.fail(r.begin, "chunk size " + std::to_string(size) + " is implausibly large");
    chunk.decompressed.resize(size);
    unsigned int out_size = size;
    std::vector<char> in(data, data + r.data_length);  // the decompressors take non-const input
    const int rc = compression == "bz2"
                       ? BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(chunk.decompressed.data()), &out_size,
                                                    in.data(), static_cast<unsigned int>(in.size()), 0, 0)
                       : roslz4_buffToBuffDecompress(in.data(), static_cast<unsigned int>(in.size()),
                                                     reinterpret_cast<char*>(chunk.decompressed.data()), &out_size);
    const int ok = compression == "bz2" ? BZ_OK : ROSLZ4_OK;
    if (rc != ok || out_size != size) file.fail(r.begin, compression + " chunk does not decompress to its size " + std::to_string(size));
    data = chunk.decompressed.data();
  } else {
    file.fail(r.begin, "unknown chunk compression '" + compression.substr(0, 32) + "'");
  }
  (void)path;
  return chunk;
}

void walkChunk(const std::string& path, const Record& chunk_record, const unsigned char* data, std::uint64_t size,
               std::set<std::uint32_t>& connections, Chunk& chunk) {
  const Walker w(path, data, size, " of the chunk at byte " + std::to_string(chunk_record.begin));
  std::uint64_t p = 0;
  std::vector<std::pair<std::uint32_t, std::uint64_t>> message_connections;
  while (p < size) {
    const Record r = w.record(p);
    if (r.op == kOpMessageData) {
      w.need64(r, "time");
      const std::uint32_t conn = w.need32(r, "conn");
      message_connections.emplace_back(conn, r.begin);
      if (r.begin > UINT32_MAX) w.fail(r.begin, "chunk offset beyond 4 GiB");
      chunk.messages[static_cast<std::uint32_t>(r.begin)] = conn;
    } else if (r.op == kOpConnection) {
      validateConnection(w, r, connections);
    } else {
      w.fail(r.begin, "unexpected record op " + std::to_string(r.op) + " inside a chunk");
    }
    p = r.end;
  }
  for (const auto& [conn, offset] : message_connections) {
    if (connections.count(conn) == 0) w.fail(offset, "message data of undefined connection " + std::to_string(conn));
  }
}

void validate(const std::string& path, const MappedFile& file) {
  if (file.size() < kMagicLength || std::memcmp(file.data(), kMagic, kMagicLength) != 0) {
    throw InputError(path, 0, "cannot open as a ROS 1 bag: the file does not start with '#ROSBAG V2.0' (not a bag, or an old format)");
  }
  const Walker w(path, file.data(), file.size(), "");
  const Record header = w.record(kMagicLength);
  if (header.op != kOpFileHeader) w.fail(header.begin, "the first record is not the bag header");
  const std::uint64_t index_pos = w.need64(header, "index_pos");
  const std::uint32_t conn_count = w.need32(header, "conn_count");
  const std::uint32_t chunk_count = w.need32(header, "chunk_count");
  const auto encryptor = header.header.find("encryptor");
  if (encryptor != header.header.end() && !encryptor->second.empty() && encryptor->second != "rosbag/NoEncryptor") {
    w.fail(header.begin, "encrypted bags are not supported");
  }
  if (index_pos == 0) w.fail(header.begin, "the bag is not indexed (run 'rosbag reindex')");

  // Walk every top-level record.
  std::set<std::uint32_t> connections;
  std::vector<Record> records;                  // in file order
  std::map<std::uint64_t, std::size_t> record_at;  // begin -> index in records
  for (std::uint64_t p = header.end; p < file.size();) {
    const Record r = w.record(p);
    switch (r.op) {
      case kOpChunk:
      case kOpIndexData:
      case kOpChunkInfo:
        break;
      case kOpConnection:
        validateConnection(w, r, connections);
        break;
      default:
        w.fail(r.begin, "unexpected record op " + std::to_string(r.op));
    }
    record_at[p] = records.size();
    records.push_back(r);
    p = r.end;
  }
  if (record_at.count(index_pos) == 0) w.fail(header.begin, "index_pos " + std::to_string(index_pos) + " is not the start of a record");

  // The index section: conn_count connections, then chunk_count chunk infos.
  std::size_t it = record_at[index_pos];
  for (std::uint32_t k = 0; k < conn_count; ++k, ++it) {
    if (it == records.size() || records[it].op != kOpConnection) {
      w.fail(it == records.size() ? file.size() : records[it].begin, "expected connection record " + std::to_string(k + 1) + " of " + std::to_string(conn_count));
    }
  }
  std::vector<Record> chunk_infos;
  for (std::uint32_t k = 0; k < chunk_count; ++k, ++it) {
    if (it == records.size() || records[it].op != kOpChunkInfo) {
      w.fail(it == records.size() ? file.size() : records[it].begin, "expected chunk info record " + std::to_string(k + 1) + " of " + std::to_string(chunk_count));
    }
    chunk_infos.push_back(records[it]);
  }

  for (const Record& info : chunk_infos) {
    if (w.need32(info, "ver") != 1) w.fail(info.begin, "chunk info version is not 1");
    w.need64(info, "start_time");
    w.need64(info, "end_time");
    const std::uint32_t count = w.need32(info, "count");
    if (static_cast<std::uint64_t>(count) * 8 != info.data_length) w.fail(info.begin, "chunk info count does not match its data length");
    for (std::uint32_t k = 0; k < count; ++k) {
      const std::uint32_t conn = le32(file.data() + info.data_begin + 8 * k);
      if (connections.count(conn) == 0) w.fail(info.data_begin + 8 * k, "chunk info names undefined connection " + std::to_string(conn));
    }
    const std::uint64_t chunk_pos = w.need64(info, "chunk_pos");
    const auto chunk_it = record_at.find(chunk_pos);
    if (chunk_it == record_at.end() || records[chunk_it->second].op != kOpChunk) {
      w.fail(info.begin, "chunk_pos " + std::to_string(chunk_pos) + " is not the start of a chunk record");
    }
    const Record& chunk_record = records[chunk_it->second];
    Chunk chunk = readChunk(path, w, chunk_record);
    const unsigned char* chunk_data =
        chunk.decompressed.empty() ? file.data() + chunk_record.data_begin : chunk.decompressed.data();
    const std::uint64_t chunk_size = chunk.decompressed.empty() ? chunk_record.data_length : chunk.decompressed.size();
    walkChunk(path, chunk_record, chunk_data, chunk_size, connections, chunk);

    // The chunk's index data records follow it, one per connection the chunk info lists.
    std::size_t index_it = chunk_it->second + 1;
    for (std::uint32_t k = 0; k < count; ++k, ++index_it) {
      if (index_it == records.size() || records[index_it].op != kOpIndexData) {
        w.fail(index_it == records.size() ? file.size() : records[index_it].begin, "expected index data record after the chunk at byte " + std::to_string(chunk_pos));
      }
      const Record& index = records[index_it];
      if (w.need32(index, "ver") != 1) w.fail(index.begin, "index data version is not 1");
      const std::uint32_t conn = w.need32(index, "conn");
      const std::uint32_t entries = w.need32(index, "count");
      if (static_cast<std::uint64_t>(entries) * 12 != index.data_length) w.fail(index.begin, "index data count does not match its data length");
      for (std::uint32_t e = 0; e < entries; ++e) {
        const std::uint32_t offset = le32(file.data() + index.data_begin + 12 * e + 8);
        const auto message = chunk.messages.find(offset);
        if (message == chunk.messages.end() || message->second != conn) {
          w.fail(index.data_begin + 12 * e, "index entry offset " + std::to_string(offset) +
                                                " is not a message of connection " + std::to_string(conn) + " in the chunk at byte " +
                                                std::to_string(chunk_pos));
        }
      }
    }
  }
}

}  // namespace

void validateBagStructure(const std::string& path) {
  static std::mutex mutex;
  static std::set<MappedFile::Key> validated;
  const MappedFile file(path);
  {
    const std::lock_guard<std::mutex> lock(mutex);
    if (validated.count(file.key())) return;
  }
  validate(path, file);
  const std::lock_guard<std::mutex> lock(mutex);
  validated.insert(file.key());
}

}  // namespace obscal::io
