// Reads a segment file and prints its loop count through the installed libraries.
#include <iostream>

#include "body/edge_loops.h"
#include "io/legacy/segment_file.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  const mannequin::BodySegment seg = mannequin::ReadSegmentFile(argv[1]);
  std::cout << "loops " << mannequin::FindEdgeLoops(seg.WorldMesh()).loops.size() << "\n";
  return 0;
}
