// The cluster of an MPI build (cluster.h): rank 0 hands out chunks of job numbers and puts the
// results back in job order; every rank runs its chunks with oneTBB inside.
//
// Protocol, per study (every rank goes through the suite's studies in the same order): a rank
// sends rank 0 an ask, carrying the rows of the chunk it has just run (none the first time);
// rank 0 answers with the next chunk, or an empty one when the study has none left, after which
// the rank moves on to the next study. A rank is at most one study ahead of rank 0, so the
// tags alternate with the study's parity. Waiting is polling with short sleeps: Open MPI's
// blocking calls spin, which would take a core from the runs on a machine shared by the ranks.

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <deque>
#include <exception>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>

#include "engine/cli/cluster.h"
#include "engine/io/runs_csv.h"

namespace mrcov::cli {
namespace {

constexpr int kAskTag = 10;    // + the study's parity
constexpr int kChunkTag = 20;  // + the study's parity
// The largest chunk: a rank returns its rows at most this many at a time.
constexpr size_t kChunkCap = 256;
// Rank 0 holds the results of at most this many chunks per rank, finished but not yet in job
// order (a slow chunk holds back the ones after it); a rank asking beyond waits.
constexpr size_t kWindowChunksPerRank = 4;
constexpr auto kPoll = std::chrono::microseconds(500);

void Check(int code, const char* call) {
  if (code != MPI_SUCCESS) throw std::runtime_error(std::string("MPI: ") + call + " failed");
}

// Bytes of one message: unsigned integers and strings, in order.
class Packer {
 public:
  void Put(uint64_t value) {
    const size_t at = bytes_.size();
    bytes_.resize(at + sizeof value);
    std::memcpy(bytes_.data() + at, &value, sizeof value);
  }
  void Put(const std::string& text) {
    Put(static_cast<uint64_t>(text.size()));
    bytes_.insert(bytes_.end(), text.begin(), text.end());
  }
  void Append(const std::vector<char>& bytes) {
    bytes_.insert(bytes_.end(), bytes.begin(), bytes.end());
  }
  const std::vector<char>& Bytes() const { return bytes_; }

 private:
  std::vector<char> bytes_;
};

class Unpacker {
 public:
  explicit Unpacker(const std::vector<char>& bytes) : bytes_(bytes) {}
  uint64_t Integer() {
    uint64_t value = 0;
    Need(sizeof value);
    std::memcpy(&value, bytes_.data() + at_, sizeof value);
    at_ += sizeof value;
    return value;
  }
  std::string Text() {
    const uint64_t size = Integer();
    Need(size);
    std::string text(bytes_.data() + at_, size);
    at_ += size;
    return text;
  }

 private:
  void Need(uint64_t size) const {
    if (size > bytes_.size() - at_) throw std::runtime_error("MPI: a truncated message");
  }
  const std::vector<char>& bytes_;
  size_t at_ = 0;
};

// Waits, sleeping between polls, for a message from `source` (or any) with `tag`; returns it.
std::vector<char> Receive(int source, int tag, int* from = nullptr) {
  MPI_Status status;
  int arrived = 0;
  for (;;) {
    Check(MPI_Iprobe(source, tag, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
    if (arrived) break;
    std::this_thread::sleep_for(kPoll);
  }
  int count = 0;
  Check(MPI_Get_count(&status, MPI_BYTE, &count), "MPI_Get_count");
  std::vector<char> bytes(static_cast<size_t>(count));
  Check(MPI_Recv(bytes.data(), count, MPI_BYTE, status.MPI_SOURCE, tag, MPI_COMM_WORLD,
                 MPI_STATUS_IGNORE),
        "MPI_Recv");
  if (from) *from = status.MPI_SOURCE;
  return bytes;
}

// Sends without spinning while the receiver is busy.
void Send(const std::vector<char>& bytes, int destination, int tag) {
  MPI_Request request;
  Check(MPI_Isend(bytes.data(), static_cast<int>(bytes.size()), MPI_BYTE, destination, tag,
                  MPI_COMM_WORLD, &request),
        "MPI_Isend");
  int done = 0;
  for (;;) {
    Check(MPI_Test(&request, &done, MPI_STATUS_IGNORE), "MPI_Test");
    if (done) return;
    std::this_thread::sleep_for(kPoll);
  }
}

// Rank 0's own share of the work: a thread running the chunks the coordinator gives it, while
// the coordinator's thread talks to the other ranks and writes.
class LocalWorker {
 public:
  LocalWorker(const engine::Study& study, const std::vector<engine::Model>& models,
              const engine::SweepOptions& options)
      : thread_([&study, &models, own = options, this]() mutable {
          own.stop = &stop_;
          own.on_progress = nullptr;
          own.abort = nullptr;
          try {
            while (const std::optional<engine::JobRange> chunk = Take()) {
              std::vector<engine::JobResult> results;
              own.jobs = *chunk;
              own.on_result = [&](const engine::JobResult& r) { results.push_back(r); };
              engine::RunSweep(study, models, own);
              Give(*chunk, std::move(results), nullptr);
            }
          } catch (...) {
            Give({}, {}, std::current_exception());
          }
        }) {}
  ~LocalWorker() {
    Stop();
    thread_.join();
  }

  // Whether it waits for a chunk.
  bool Asking() {
    const std::lock_guard<std::mutex> lock(mutex_);
    return asking_ && !assigned_;
  }
  // A chunk to run, or none: the end.
  void Assign(std::optional<engine::JobRange> chunk) {
    const std::lock_guard<std::mutex> lock(mutex_);
    assigned_ = true;
    chunk_ = chunk;
    changed_.notify_all();
  }
  // The results of the chunk it ran, once it has; rethrows what the runs threw.
  std::optional<std::pair<engine::JobRange, std::vector<engine::JobResult>>> Returned() {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (error_) std::rethrow_exception(std::exchange(error_, nullptr));
    return std::exchange(returned_, std::nullopt);
  }
  // Sleeps until it returns results (or, unless its ask is already waiting, asks), or for
  // `most`.
  void Wait(std::chrono::microseconds most, bool ask_waiting) {
    std::unique_lock<std::mutex> lock(mutex_);
    changed_.wait_for(
        lock, most, [&] { return returned_ || error_ || (!ask_waiting && asking_ && !assigned_); });
  }
  // Stops it starting runs (an interruption): it returns what it finished.
  void Interrupt() { stop_.store(true); }
  // Stops it starting runs and ends it once the runs in progress are done.
  void Stop() {
    stop_.store(true);
    const std::lock_guard<std::mutex> lock(mutex_);
    ended_ = true;
    changed_.notify_all();
  }

 private:
  std::optional<engine::JobRange> Take() {
    std::unique_lock<std::mutex> lock(mutex_);
    if (ended_) return std::nullopt;
    asking_ = true;
    assigned_ = false;
    changed_.notify_all();
    changed_.wait(lock, [&] { return assigned_ || ended_; });
    asking_ = false;
    return ended_ ? std::nullopt : chunk_;
  }
  void Give(engine::JobRange chunk, std::vector<engine::JobResult> results,
            std::exception_ptr error) {
    const std::lock_guard<std::mutex> lock(mutex_);
    if (error) {
      error_ = error;
    } else {
      returned_.emplace(chunk, std::move(results));
    }
    changed_.notify_all();
  }

  std::mutex mutex_;
  std::condition_variable changed_;
  bool asking_ = false;
  bool assigned_ = false;
  bool ended_ = false;
  std::optional<engine::JobRange> chunk_;
  std::optional<std::pair<engine::JobRange, std::vector<engine::JobResult>>> returned_;
  std::exception_ptr error_;
  std::atomic<bool> stop_{false};
  std::thread thread_;  // last: it starts once the rest exists
};

// Rank 0's book of a study's jobs: which chunk goes next, and the results not yet delivered.
class Coordinator {
 public:
  Coordinator(const engine::Study& study, const std::vector<engine::Model>& models,
              const engine::SweepOptions& options, int ranks)
      : study_(study),
        options_(options),
        csv_(study),
        ranks_(static_cast<size_t>(ranks)),
        first_(std::min(options.jobs.begin, engine::JobCount(study))),
        last_(std::max(first_, std::min(options.jobs.end, engine::JobCount(study)))),
        next_(first_),
        base_(first_) {
    outcome_.total = last_ - first_;
    for (size_t m = 0; m < models.size() && options.earlier; ++m) {
      earlier_.push_back(options.earlier->RunsOf(models[m]));
    }
  }

  // The next chunk for a rank running `threads` threads; an empty one when there is none left;
  // nothing when the rank must wait for the results ahead of it to be delivered.
  std::optional<engine::JobRange> NextChunk(size_t threads) {
    if (next_ == last_ || (options_.stop && options_.stop->load())) return engine::JobRange{};
    const size_t window_end = base_ + kWindowChunksPerRank * ranks_ * kChunkCap;
    // The jobs an earlier study of the suite ran are rank 0's already: taken, not handed out
    // (the other ranks do not have them).
    while (next_ < last_ && next_ < window_end) {
      std::optional<engine::JobResult> made = Earlier(next_);
      if (!made) break;
      window_.push_back({State::kDone, std::move(*made)});
      ++next_;
    }
    if (next_ == last_) return engine::JobRange{};
    // Guided: large chunks first, smaller ones towards the end so that the ranks end together,
    // each at least a few jobs per thread (a chunk's last runs leave threads idle).
    const size_t left = last_ - next_;
    const size_t size = std::clamp((left + 2 * ranks_ - 1) / (2 * ranks_),
                                   std::min(4 * threads, kChunkCap), kChunkCap);
    size_t end = std::min(last_, next_ + size);
    // End at a model's last seed when the chunk spans one: the next chunk then does not compute
    // the model's nominal path again.
    const auto seeds = static_cast<size_t>(study_.seed_count);
    if (end < last_ && end / seeds * seeds > next_) end = end / seeds * seeds;
    end = std::min(end, window_end);
    if (end <= next_) return std::nullopt;
    for (size_t job = next_ + 1; job < end; ++job) {
      if (Earlier(job)) end = job;
    }
    const engine::JobRange chunk{next_, end};
    window_.resize(end - base_);
    next_ = end;
    ++in_flight_;
    return chunk;
  }

  // A chunk's results, any order; the chunk's jobs without one did not run (stopped).
  void Returned(const engine::JobRange& chunk, std::vector<engine::JobResult> results) {
    --in_flight_;
    for (size_t job = chunk.begin; job < chunk.end; ++job) Slot(job).state = State::kMissing;
    for (engine::JobResult& r : results) {
      if (r.job < chunk.begin || r.job >= chunk.end) {
        throw std::runtime_error("MPI: a result of job " + std::to_string(r.job) +
                                 " outside its chunk");
      }
      Slot(r.job) = {State::kDone, std::move(r)};
    }
  }
  void Returned(const engine::JobRange& chunk, Unpacker& rows) {
    std::vector<engine::JobResult> results;
    for (uint64_t n = rows.Integer(); n > 0; --n) {
      const size_t job = rows.Integer();
      std::string runs_row = rows.Text();
      std::string timing_row = rows.Text();
      runs_row.pop_back();  // the newlines
      timing_row.pop_back();
      const std::string where = "the runs.csv row of job " + std::to_string(job) + " from a rank";
      results.push_back(csv_.Parse(job, runs_row, where, timing_row, where));
    }
    Returned(chunk, std::move(results));
  }

  // Delivers the results now in job order; true when it delivered any.
  bool Deliver() {
    bool any = false;
    while (!window_.empty() && window_.front().state != State::kWaiting) {
      Entry& front = window_.front();
      if (front.state == State::kDone) {
        ++outcome_.finished;
        if (options_.on_result) options_.on_result(front.result);
      } else {
        NoteMissing(base_, base_ + 1);
      }
      window_.pop_front();
      ++base_;
      any = true;
    }
    if (any && options_.on_progress) {
      const auto now = std::chrono::steady_clock::now();
      if (now - last_progress_ > std::chrono::milliseconds(200)) {
        last_progress_ = now;
        options_.on_progress(outcome_.finished, outcome_.total);
      }
    }
    return any;
  }

  bool AllReturned() const { return in_flight_ == 0 && window_.empty(); }

  // The outcome once every chunk returned; or, aborting, the outcome so far with every job not
  // delivered missing.
  const engine::SweepOutcome& Outcome() {
    for (; !window_.empty(); window_.pop_front(), ++base_) {
      if (window_.front().state == State::kDone) {
        ++outcome_.finished;
        if (options_.on_result) options_.on_result(window_.front().result);
      } else {
        NoteMissing(base_, base_ + 1);
      }
    }
    NoteMissing(next_, last_);
    next_ = last_;
    if (options_.on_progress) options_.on_progress(outcome_.finished, outcome_.total);
    return outcome_;
  }

 private:
  enum class State { kWaiting, kDone, kMissing };
  struct Entry {
    State state = State::kWaiting;
    engine::JobResult result;
  };
  Entry& Slot(size_t job) { return window_.at(job - base_); }
  // Job `job` as an earlier study of the suite ran it, if one did.
  std::optional<engine::JobResult> Earlier(size_t job) const {
    if (earlier_.empty()) return std::nullopt;
    engine::JobResult r;
    r.job = job;
    r.index = engine::JobAt(study_, job);
    const engine::RunMemo::Runs* runs =
        earlier_[r.index.point * study_.algorithms.size() + r.index.algorithm];
    if (!runs) return std::nullopt;
    r.run_seed = engine::RunSeedOf(study_, r.index);
    const auto found = runs->find(r.run_seed);
    if (found == runs->end()) return std::nullopt;
    r.summary = found->second;
    return r;
  }
  void NoteMissing(size_t from, size_t to) {
    if (from >= to) return;
    if (!outcome_.missing.empty() && outcome_.missing.back().end == from) {
      outcome_.missing.back().end = to;
    } else {
      outcome_.missing.push_back({from, to});
    }
  }

  const engine::Study& study_;
  const engine::SweepOptions& options_;
  const io::RunsCsv csv_;
  std::vector<const engine::RunMemo::Runs*> earlier_;  // by model: the runs made before
  const size_t ranks_;
  const size_t first_, last_;
  size_t next_;  // the first job not handed out
  size_t base_;  // the first job not delivered: window_[0]'s
  std::deque<Entry> window_;
  size_t in_flight_ = 0;
  engine::SweepOutcome outcome_;
  std::chrono::steady_clock::time_point last_progress_ = std::chrono::steady_clock::now();
};

std::vector<char> ChunkMessage(size_t study, const engine::JobRange& chunk) {
  Packer p;
  p.Put(study);
  p.Put(chunk.begin);
  p.Put(chunk.end);
  return p.Bytes();
}

}  // namespace

Cluster::Cluster() {
  if (!UnderLauncher()) return;
  int provided = 0;
  // Only the calling thread talks MPI: rank 0's runs are on threads of their own.
  Check(MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided), "MPI_Init_thread");
  joined_ = true;
  Check(MPI_Comm_rank(MPI_COMM_WORLD, &rank_), "MPI_Comm_rank");
  Check(MPI_Comm_size(MPI_COMM_WORLD, &size_), "MPI_Comm_size");
}

Cluster::~Cluster() {
  if (joined_) MPI_Finalize();
}

std::vector<int> Cluster::Gather(int code) const {
  std::vector<int> codes(static_cast<size_t>(size_), code);
  if (joined_) {
    Check(MPI_Allgather(&code, 1, MPI_INT, codes.data(), 1, MPI_INT, MPI_COMM_WORLD),
          "MPI_Allgather");
  }
  return codes;
}

engine::SweepOutcome Cluster::Coordinate(const engine::Study& study,
                                         const std::vector<engine::Model>& models,
                                         const engine::SweepOptions& options) const {
  if (size_ == 1) return engine::RunSweep(study, models, options);
  const size_t index = studies_++;
  const int ask_tag = kAskTag + static_cast<int>(index % 2);
  const int chunk_tag = kChunkTag + static_cast<int>(index % 2);
  Coordinator book(study, models, options, size_);
  LocalWorker local(study, models, options);
  const auto own_threads = static_cast<size_t>(std::max(options.threads, 1));
  std::deque<std::pair<int, size_t>> waiting;  // ranks asking beyond the window, their threads
  int ended = 0;                               // ranks told the study has no chunk left for them
  bool local_ended = false;
  // Answers an ask; false when the rank must wait.
  auto answer = [&](int rank, size_t threads) {
    const std::optional<engine::JobRange> chunk = book.NextChunk(threads);
    if (!chunk) return false;
    const bool end = chunk->begin == chunk->end;
    if (rank == 0) {
      local.Assign(end ? std::nullopt : chunk);
      local_ended = end;
    } else {
      Send(ChunkMessage(index, *chunk), rank, chunk_tag);
      ended += end ? 1 : 0;
    }
    return true;
  };
  while (!(local_ended && ended == size_ - 1 && book.AllReturned())) {
    if (options.abort && options.abort->load()) {
      std::exception_ptr error;
      engine::SweepOutcome outcome;
      try {
        outcome = book.Outcome();
      } catch (...) {
        error = std::current_exception();
      }
      if (options.on_abort) options.on_abort(outcome, error);
      Abort(1);  // on_abort ends the process; this is in case it did not
    }
    if (options.stop && options.stop->load()) local.Interrupt();
    bool busy = false;
    if (auto returned = local.Returned()) {
      book.Returned(returned->first, std::move(returned->second));
      busy = true;
    }
    auto local_waiting = [&] {
      return std::any_of(waiting.begin(), waiting.end(),
                         [](const auto& w) { return w.first == 0; });
    };
    if (!local_ended && local.Asking() && !local_waiting()) {
      waiting.emplace_back(0, own_threads);
      busy = true;
    }
    int arrived = 0;
    MPI_Status status;
    Check(MPI_Iprobe(MPI_ANY_SOURCE, ask_tag, MPI_COMM_WORLD, &arrived, &status), "MPI_Iprobe");
    if (arrived) {
      int rank = 0;
      const std::vector<char> bytes = Receive(status.MPI_SOURCE, ask_tag, &rank);
      Unpacker ask(bytes);
      if (ask.Integer() != index) throw std::logic_error("MPI: an ask for another study");
      const size_t threads = ask.Integer();
      const engine::JobRange chunk{ask.Integer(), ask.Integer()};
      if (chunk.begin != chunk.end) book.Returned(chunk, ask);
      waiting.emplace_back(rank, threads);
      busy = true;
    }
    busy = book.Deliver() || busy;
    // The asks in order, as far as the window lets them go.
    while (!waiting.empty() && answer(waiting.front().first, waiting.front().second)) {
      waiting.pop_front();
      busy = true;
    }
    if (!busy) local.Wait(kPoll, local_waiting());
  }
  return book.Outcome();
}

void Cluster::Work(const engine::Study& study, const std::vector<engine::Model>& models,
                   const engine::SweepOptions& options) const {
  const size_t index = studies_++;
  const int ask_tag = kAskTag + static_cast<int>(index % 2);
  const int chunk_tag = kChunkTag + static_cast<int>(index % 2);
  const io::RunsCsv csv(study);
  Packer ask;
  ask.Put(index);
  ask.Put(static_cast<uint64_t>(std::max(options.threads, 1)));
  ask.Put(0);  // no chunk run yet
  ask.Put(0);
  for (;;) {
    Send(ask.Bytes(), 0, ask_tag);
    const std::vector<char> bytes = Receive(0, chunk_tag);
    Unpacker message(bytes);
    if (message.Integer() != index) throw std::logic_error("MPI: a chunk of another study");
    const engine::JobRange chunk{message.Integer(), message.Integer()};
    if (chunk.begin == chunk.end) return;
    Packer rows;
    uint64_t made = 0;
    engine::SweepOptions own = options;
    own.jobs = chunk;
    own.on_progress = nullptr;
    own.abort = nullptr;
    own.on_result = [&](const engine::JobResult& r) {
      rows.Put(r.job);
      rows.Put(csv.Row(r));
      rows.Put(csv.TimingRow(r));
      ++made;
      if (options.on_result) options.on_result(r);
    };
    engine::RunSweep(study, models, own);
    ask = Packer();
    ask.Put(index);
    ask.Put(static_cast<uint64_t>(std::max(options.threads, 1)));
    ask.Put(chunk.begin);
    ask.Put(chunk.end);
    ask.Put(made);
    ask.Append(rows.Bytes());
  }
}

void Cluster::Abort(int code) const {
  std::fflush(nullptr);
  if (joined_) MPI_Abort(MPI_COMM_WORLD, code);
  std::_Exit(code);
}

}  // namespace mrcov::cli
