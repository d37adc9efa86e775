#pragma once
// Point-to-point exchange among a few neighbouring ranks (MPI-3 neighbourhood collectives
// on a distributed graph). Each call moves one buffer of doubles to each neighbour and
// receives one from each; ranks that are not neighbours exchange nothing, so the cost per
// rank depends on its neighbours and their data, not on the number of ranks or particles.
#include <mpi.h>

#include <vector>

namespace soilcfd {

class NeighbourExchange {
 public:
  explicit NeighbourExchange(MPI_Comm comm);
  ~NeighbourExchange();
  NeighbourExchange(const NeighbourExchange&) = delete;
  NeighbourExchange& operator=(const NeighbourExchange&) = delete;

  // Collective over `comm`. `ranks` must be symmetric: q lists r exactly if r lists q.
  void setNeighbours(const std::vector<int>& ranks);
  const std::vector<int>& neighbours() const { return neighbours_; }
  int count() const { return static_cast<int>(neighbours_.size()); }

  // Collective over the neighbourhood. send[k] goes to neighbours()[k]; what neighbour k
  // sent lands in recv[recvStart[k] .. recvStart[k+1]).
  void exchange(const std::vector<std::vector<double>>& send, std::vector<double>& recv,
                std::vector<int>& recvStart);

  long long messagesSent() const { return messages_; }
  long long doublesSent() const { return doubles_; }

 private:
  MPI_Comm comm_;
  MPI_Comm graph_ = MPI_COMM_NULL;
  std::vector<int> neighbours_;
  std::vector<int> sendCounts_, sendDispls_, recvCounts_, recvDispls_;
  std::vector<double> packed_;
  long long messages_ = 0, doubles_ = 0;
};

}  // namespace soilcfd
