#include "soilcfd/neighbour_exchange.hpp"

#include <algorithm>

namespace soilcfd {

NeighbourExchange::NeighbourExchange(MPI_Comm comm) : comm_(comm) {}

NeighbourExchange::~NeighbourExchange() {
  if (graph_ != MPI_COMM_NULL) MPI_Comm_free(&graph_);
}

void NeighbourExchange::setNeighbours(const std::vector<int>& ranks) {
  neighbours_ = ranks;
  std::sort(neighbours_.begin(), neighbours_.end());
  if (graph_ != MPI_COMM_NULL) MPI_Comm_free(&graph_);
  const int n = count();
  // Same list in and out (symmetric); no reordering, so graph ranks are comm ranks.
  MPI_Dist_graph_create_adjacent(comm_, n, neighbours_.data(), MPI_UNWEIGHTED, n,
                                 neighbours_.data(), MPI_UNWEIGHTED, MPI_INFO_NULL, 0, &graph_);
}

void NeighbourExchange::exchange(const std::vector<std::vector<double>>& send,
                                 std::vector<double>& recv, std::vector<int>& recvStart) {
  const int n = count();
  sendCounts_.assign(n, 0);
  sendDispls_.assign(n, 0);
  recvCounts_.assign(n, 0);
  recvDispls_.assign(n, 0);
  int total = 0;
  for (int k = 0; k < n; ++k) {
    sendCounts_[k] = static_cast<int>(send[k].size());
    sendDispls_[k] = total;
    total += sendCounts_[k];
    if (sendCounts_[k] > 0) ++messages_;
  }
  doubles_ += total;
  packed_.resize(total);
  for (int k = 0; k < n; ++k) std::copy(send[k].begin(), send[k].end(), packed_.begin() + sendDispls_[k]);

  MPI_Neighbor_alltoall(sendCounts_.data(), 1, MPI_INT, recvCounts_.data(), 1, MPI_INT, graph_);
  recvStart.assign(n + 1, 0);
  for (int k = 0; k < n; ++k) {
    recvDispls_[k] = recvStart[k];
    recvStart[k + 1] = recvStart[k] + recvCounts_[k];
  }
  recv.resize(recvStart[n]);
  MPI_Neighbor_alltoallv(packed_.data(), sendCounts_.data(), sendDispls_.data(), MPI_DOUBLE,
                         recv.data(), recvCounts_.data(), recvDispls_.data(), MPI_DOUBLE, graph_);
}

}  // namespace soilcfd
