#include "report_worker.h"

#include <ros/console.h>

#include <filesystem>

namespace adaptive_bt::nodelets
{
namespace fs = std::filesystem;

ReportWorker::ReportWorker(std::string name, report::RunReportWriter writer)
    : name_(std::move(name)), writer_(std::move(writer)), thread_([this] { run(); })
{
}

ReportWorker::~ReportWorker()
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stopping_ = true;
    for (const auto& r : queue_)
      ROS_WARN("executor '%s': report %s not written: the executor is shutting down (make it with build/bin/report)",
               name_.c_str(), r.out_dir.c_str());
    queue_.clear();
  }
  wake_.notify_all();
  thread_.join();
}

void ReportWorker::enqueue(report::RunReportRequest request)
{
  {
    std::lock_guard<std::mutex> lock(mutex_);
    queue_.push_back(std::move(request));
  }
  wake_.notify_one();
}

void ReportWorker::run()
{
  while (true)
  {
    report::RunReportRequest request;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (queue_.empty())
        return;
      request = std::move(queue_.front());
      queue_.pop_front();
    }
    writeOne(request);
  }
}

void ReportWorker::writeOne(const report::RunReportRequest& request) const
{
  const std::string final_dir = request.out_dir;
  report::RunReportRequest partial = request;
  partial.out_dir = final_dir + ".writing";
  std::string failure;
  try
  {
    writer_.write(partial);
  }
  catch (const std::exception& ex)
  {
    failure = ex.what();
  }
  // What was written is kept either way (a table without its plot still helps), but only a
  // complete report takes the final name: an incomplete one becomes DIR.incomplete.
  const std::string renamed = failure.empty() ? final_dir : final_dir + ".incomplete";
  std::error_code ec;
  if (fs::exists(partial.out_dir, ec))
    fs::rename(partial.out_dir, renamed, ec);
  if (ec)
    failure += (failure.empty() ? "" : "; ") + std::string("cannot rename ") + partial.out_dir + " to " + renamed +
               ": " + ec.message();
  if (failure.empty())
    ROS_INFO("executor '%s': report: %s", name_.c_str(), final_dir.c_str());
  else
    ROS_ERROR(
        "executor '%s': the report %s is incomplete: %s (rebuild it with build/bin/report %s --trial N --out DIR)",
        name_.c_str(), final_dir.c_str(), failure.c_str(), request.db_path.c_str());
}

}  // namespace adaptive_bt::nodelets
