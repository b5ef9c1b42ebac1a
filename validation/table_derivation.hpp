#pragma once
// Derives the tables the analysis compiles in (analysis/validated_tables.hpp) from the validation
// recordings. Only the build's table writer, its fallback definition and the test that holds the
// compiled-in tables equal to a fresh derivation call it.
#include "analysis/validated_tables.hpp"

namespace og::api {

ValidatedTables derive_validated_tables();

}  // namespace og::api
