#include "framework/output/summary_writer.hpp"

#include <utility>

#include "framework/core/error.hpp"
#include "framework/output/root_task.hpp"

namespace ispg {

SummaryWriter::SummaryWriter(std::string path, const Communicator& comm) : path_(std::move(path)), comm_(comm) {}

JsonValue& SummaryWriter::section(const std::string& name) {
  JsonValue& value = root_[name];
  if (value.is_null()) value = JsonValue::object();
  if (!value.is_object())
    throw Error("summary '" + path_ + "': key '" + name + "' holds a " + to_string(value.kind()) +
                ", not a section (object)");
  return value;
}

void SummaryWriter::write() const {
  run_on_root(comm_, [&] { write_json_file(path_, root_); });
}

}  // namespace ispg
