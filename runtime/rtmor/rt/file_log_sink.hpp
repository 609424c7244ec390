// The base of the file sinks (CsvLogSink, BinaryLogSink): a LogSink that writes whole records
// to a file and counts a record as written only once write(2) has put every byte of it into
// the file and, at finish(), fsync(2) has put the file on the disk.
//
// Why not stdio: fprintf/fwrite succeed while the bytes wait in the FILE's buffer; the
// write(2) behind them fails later, for a buffer of many records at once, after part of it
// may have reached the file. Counting the calls that returned would count records handed over,
// not records written, and the file could end inside a record: on a full disk the log said
// "written 4997, dropped 0" for a CSV that held 534 rows, the last one cut.
//
// Method: the derived sink encodes each record and append()s its bytes. They are collected in
// a buffer allocated once (kBufferBytes, at most kBufferRecords records), which goes to the
// file with write(2) (retried after a short write and EINTR) when the next record would not
// fit, and at finish(). The end of each record in the buffer is kept, so that after a failed
// or short write the records whose bytes all reached the file count as written and the rest
// as failed, and the file is truncated back to the end of the last whole record. After the
// first failure nothing more is written (a later success would leave a gap that looks like
// data): every further record counts as failed, at no I/O cost, so the writer thread keeps
// draining the ring and the loop never notices. finish() writes the buffer out, fsyncs a
// regular file and closes it; when fsync fails it is not known which records are on the disk,
// so none counts as written and the file is truncated back to its header.
//
// Invariant, for a regular file once finish() returned: the file holds the header and exactly
// the records counted as written, whole, and nothing after them. A target that is not a
// regular file (/dev/null, a terminal) is written the same way but cannot be synced or
// truncated; its records count as written once write(2) took them.
#pragma once

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "rtmor/rt/log_writer.hpp"

namespace rtmor::rt {

class FileLogSink : public LogSink {
 public:
  static constexpr std::size_t kBufferBytes = 64 * 1024;
  static constexpr std::size_t kBufferRecords = 1024;

  ~FileLogSink() override { finish_file(); }
  FileLogSink(const FileLogSink&) = delete;
  FileLogSink& operator=(const FileLogSink&) = delete;

  void finish() override { finish_file(); }

  LogSinkState state() const noexcept override {
    return {static_cast<std::uint64_t>(buffered_records_), failed_, error_, operation_};
  }

 protected:
  // Opens (creates or truncates) `path` and writes `header` to it; throws std::runtime_error
  // naming the file and the reason when either fails (a header cut short is truncated away).
  FileLogSink(const std::string& path, const void* header, std::size_t header_size)
      : bytes_(new unsigned char[kBufferBytes]), ends_(new std::size_t[kBufferRecords]) {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);
    if (fd_ < 0)
      throw std::runtime_error("cannot open log file " + path +
                               " for writing: " + std::strerror(errno));
    struct stat info {};
    regular_ = ::fstat(fd_, &info) == 0 && S_ISREG(info.st_mode);
    std::size_t done = 0;
    const int error = write_all(static_cast<const unsigned char*>(header), header_size, done);
    if (error != 0) {
      if (regular_ && ::ftruncate(fd_, 0) != 0) {
        // No partial header is left when this works; the header's error is the one to report.
      }
      ::close(fd_);
      fd_ = -1;
      throw std::runtime_error("cannot write the header of log file " + path + ": " +
                               std::strerror(error));
    }
    header_size_ = header_size;
    file_bytes_ = header_size;
  }

  // Takes one encoded record. Never throws; see state().
  void append(const void* record, std::size_t size) noexcept {
    if (error_ == 0 && fd_ < 0)  // after finish(): the file is closed
      fail(EBADF, "write after the log was finished");
    if (size > kBufferBytes) {
      reject(EOVERFLOW, "write (a record larger than the sink's buffer)");
      return;
    }
    if (error_ != 0) {
      ++failed_;
      return;
    }
    if (size > kBufferBytes - buffered_bytes_ || buffered_records_ == kBufferRecords) {
      write_buffer();
      if (error_ != 0) {
        ++failed_;
        return;
      }
    }
    std::memcpy(bytes_.get() + buffered_bytes_, record, size);
    buffered_bytes_ += size;
    ends_[buffered_records_++] = buffered_bytes_;
  }

  // Counts one record that could not be encoded as failed, and stops the file there (the
  // first failure ends what the file holds, as for a failed write).
  void reject(int error, const char* operation) noexcept {
    fail(error, operation);
    ++failed_;
  }

 private:
  // Writes bytes[0, size) at the file's end, retrying after a short write or EINTR; `done`
  // is how many reached the file. Returns 0 or the errno of the failure (EIO when write(2)
  // makes no progress without saying why).
  int write_all(const unsigned char* bytes, std::size_t size, std::size_t& done) noexcept {
    done = 0;
    while (done < size) {
      const ssize_t n = ::write(fd_, bytes + done, size - done);
      if (n > 0)
        done += static_cast<std::size_t>(n);
      else if (n < 0 && errno == EINTR)
        continue;
      else
        return n < 0 ? errno : EIO;
    }
    return 0;
  }

  // Writes the buffer out. On a failure, the records wholly in the file are written, the
  // others failed, and the bytes of a partial record are truncated away.
  void write_buffer() noexcept {
    std::size_t done = 0;
    const int error = write_all(bytes_.get(), buffered_bytes_, done);
    std::size_t whole = buffered_records_;
    if (error != 0) {
      whole = 0;
      while (whole < buffered_records_ && ends_[whole] <= done)
        ++whole;
    }
    written_ += whole;
    failed_ += buffered_records_ - whole;
    file_bytes_ += whole == 0 ? 0 : ends_[whole - 1];
    buffered_bytes_ = 0;
    buffered_records_ = 0;
    if (error != 0) {
      const bool first = error_ == 0;
      fail(error, "write");
      if (regular_ && ::ftruncate(fd_, static_cast<off_t>(file_bytes_)) != 0 && first)
        operation_ = "write (and truncating the partial record failed)";
    }
  }

  void fail(int error, const char* operation) noexcept {
    if (error_ == 0) {
      error_ = error;
      operation_ = operation;
    }
  }

  void finish_file() noexcept {
    if (fd_ < 0)
      return;
    // Records buffered before a failure are written out: only a rejected record (reject())
    // leaves any, and those before it were taken before the failure.
    if (buffered_records_ > 0)
      write_buffer();
    // Synced after a failed write too: the records before it count as written only once they
    // are on the disk.
    if (regular_ && ::fsync(fd_) != 0) {
      // Which records are on the disk is unknown: none counts, and the file is cut back to
      // its header, so that it still holds exactly the records counted as written.
      const int error = errno;
      const bool first = error_ == 0;
      fail(error, "fsync");
      failed_ += written_;
      written_ = 0;
      file_bytes_ = header_size_;
      if (::ftruncate(fd_, static_cast<off_t>(file_bytes_)) != 0 && first)
        operation_ = "fsync (and truncating the file to its header failed)";
    }
    // After a successful fsync the records are on the disk and close(2) cannot lose them;
    // a file that cannot be synced (not a regular file) reports a deferred write error here.
    if (::close(fd_) != 0 && !regular_ && error_ == 0) {
      fail(errno, "close");
      failed_ += written_;
      written_ = 0;
    }
    fd_ = -1;
  }

  int fd_ = -1;
  bool regular_ = false;
  std::unique_ptr<unsigned char[]> bytes_;
  std::unique_ptr<std::size_t[]> ends_;  // end offset in bytes_ of each buffered record
  std::size_t buffered_bytes_ = 0;
  std::size_t buffered_records_ = 0;
  std::uint64_t written_ = 0, failed_ = 0;
  std::size_t header_size_ = 0;
  std::size_t file_bytes_ = 0;  // header + records written: what the file must hold
  int error_ = 0;
  const char* operation_ = "";
};

}  // namespace rtmor::rt
