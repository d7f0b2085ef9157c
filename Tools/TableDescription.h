// TableDescription.h — ruppert-mesh --describe: MeshOptionTable.h and
// MeshStatisticTable.h as JSON, so that scripts (and Testing/Contract) can
// read every option's and statistic's name on every face, its default and
// its range without parsing C++.
#pragma once

#include <ostream>

namespace ruppert_mesh
{

// {"options": [...], "statistics": [...], "vertex_kinds": [...]}
void describeTables(std::ostream& out);

} // namespace ruppert_mesh
