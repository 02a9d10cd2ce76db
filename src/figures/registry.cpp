#include "figures/figure_data.hpp"

namespace kneewalk::figures {

const std::map<std::string, DataFn>& figure_data_registry() {
  static const std::map<std::string, DataFn> registry{
      {"fig09", fig09_data},
  };
  return registry;
}

}  // namespace kneewalk::figures
