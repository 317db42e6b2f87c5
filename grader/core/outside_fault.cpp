#include "grader/core/outside_fault.h"

namespace grader {

const char* faultOriginName(FaultOrigin origin) {
  switch (origin) {
    case FaultOrigin::Instructor: return "instructor";
    case FaultOrigin::Machine: return "machine";
    case FaultOrigin::Grader: return "grader";
  }
  return "grader";
}

}  // namespace grader
