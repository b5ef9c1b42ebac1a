// validated_tables() for the program that writes the build's tables: it has no tables yet.
#include "table_derivation.hpp"

namespace og::api {

const ValidatedTables& validated_tables() {
  static const ValidatedTables tables = derive_validated_tables();
  return tables;
}

}  // namespace og::api
