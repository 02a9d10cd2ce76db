#include "spec/knee_table_file.hpp"

#include <stdexcept>

#include "io/dataset.hpp"

namespace kneewalk::figures {

std::shared_ptr<const KneeTable> read_knee_table(const std::string& path) {
  const io::Dataset d = io::read_csv(path);
  try {
    return std::make_shared<const KneeTable>(d.numbers("t"), d.numbers("angle"));
  } catch (const ParameterError& e) {
    throw std::runtime_error(path + ": " + e.what());
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(path + ": " + e.what());
  }
}

ReferenceParams with_knee_table(ReferenceParams ref, std::shared_ptr<const KneeTable> table, bool keep_tset,
                                bool keep_delta) {
  if (!keep_tset) ref.Tset = table->period();
  if (!keep_delta) ref.delta = 0.0;
  ref.table = std::move(table);
  return ref;
}

}  // namespace kneewalk::figures
