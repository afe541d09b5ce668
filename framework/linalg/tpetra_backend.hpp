#pragma once
// INTERNAL to framework/linalg: the Tpetra types behind DistributedMatrix and LinearSolver.
// Only framework/linalg/*.cpp include this header (it pulls in Tpetra); physics modules and
// other layers use the plain-C++ public headers.
//
// Debian 12's Trilinos 13.2 instantiates exactly one Tpetra type set: Scalar double,
// LocalOrdinal int, GlobalOrdinal long long, Node Serial; the default template arguments
// select it.
#include <Teuchos_RCP.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>
#include <Tpetra_Operator.hpp>

#include <type_traits>

#include "framework/core/types.hpp"
#include "framework/linalg/distributed_matrix.hpp"

namespace ispg::linalg_detail {

using TpetraMap = Tpetra::Map<>;
using TpetraMatrix = Tpetra::CrsMatrix<>;
using TpetraGraph = Tpetra::CrsGraph<>;
using TpetraMultiVector = Tpetra::MultiVector<>;
using TpetraOperator = Tpetra::Operator<>;
using TpetraLO = TpetraMap::local_ordinal_type;
using TpetraGO = TpetraMap::global_ordinal_type;

static_assert(std::is_same_v<TpetraGO, GlobalId>,
              "GlobalId must be Tpetra's only instantiated global ordinal (long long)");
static_assert(std::is_same_v<TpetraMatrix::scalar_type, double>, "Tpetra scalar must be double");

/// The solver's view of a DistributedMatrix: the assembled owned matrix (row, domain and
/// range map = owned rows).
struct MatrixAccess {
  static Teuchos::RCP<TpetraMatrix> owned_matrix(const DistributedMatrix& matrix);
  static Teuchos::RCP<const TpetraMap> owned_map(const DistributedMatrix& matrix);
};

/// Copies an owned std::vector into a one-column Tpetra vector on `map` (and back).
Teuchos::RCP<TpetraMultiVector> to_tpetra(const Teuchos::RCP<const TpetraMap>& map,
                                          const std::vector<double>& values);
void from_tpetra(const TpetraMultiVector& vector, std::vector<double>& values);

}  // namespace ispg::linalg_detail
