// Structural validation of a ROS 1 bag (format 2.0) before librosbag reads it.
//
// librosbag trusts its input: a bag with one changed byte can make it read past a buffer or
// dereference garbage (Bag::readHeaderFromBuffer, ros::Header::parse, message data copied out of a
// chunk without a bounds check). validateBagStructure walks every record of the file and checks
// exactly what librosbag later relies on, so that a corrupted bag is refused with a message instead
// of crashing the process.
//
// Contract
//   Checks, with every length and offset compared against the file size (or the chunk size):
//   - the "#ROSBAG V2.0\n" magic; the file header record (op 0x03) with index_pos, conn_count and
//     chunk_count of the right widths; no encryptor other than rosbag/NoEncryptor;
//   - every top-level record: header length, header fields (length-prefixed "name=value", summing
//     to the header length exactly), an 'op' field of one byte, the fields each op needs with their
//     sizes, and the data length;
//   - chunks (op 0x05): compression none, bz2 or lz4; the decompressed size equals the 'size' field;
//     the records inside (message data 0x02, connection 0x07) fill the chunk exactly; message
//     data refer to connections defined in the bag;
//   - connection records: their data is a well-formed field list with type and md5sum;
//   - index data records (op 0x04) follow their chunk, version 1, count * 12 bytes of data, and each
//     entry's offset is the start of a message data record of that connection in the chunk;
//   - at index_pos exactly conn_count connection records, then chunk_count chunk info records
//     (version 1, count * 8 bytes of data) whose chunk_pos is the start of a chunk record followed
//     by as many index data records as the chunk info lists connections.
//   Throws InputError("<path>: ... at byte <offset>") on the first violation, and for a file that
//   cannot be opened or is a directory. Pure function of the file's bytes: the same file gives the
//   same verdict on every run. A file that passes is remembered (by device, inode, size and
//   modification time), so repeated calls within a process cost one validation.
#pragma once

#include <string>

namespace obscal::io {

void validateBagStructure(const std::string& path);

}  // namespace obscal::io
