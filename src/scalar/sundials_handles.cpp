#include "scalar/sundials_handles.hpp"

#include <arkode/arkode_arkstep.h>
#include <arkode/arkode_erkstep.h>

#include "core/error.hpp"

namespace freeboard::scalar {

void check_sundials(int code, const char* function) {
  FREEBOARD_CHECK(code >= 0, SolverError, "tracer integrator: SUNDIALS " << function << " returned " << code);
}

void check_created(bool is_created, const char* create_function) {
  FREEBOARD_CHECK(is_created, SolverError, "tracer integrator: SUNDIALS " << create_function << " failed");
}

SundialsContext::SundialsContext() { check_sundials(SUNContext_Create(nullptr, &m_context), "SUNContext_Create"); }

SundialsContext::~SundialsContext() { SUNContext_Free(&m_context); }

SerialVector::SerialVector(long length, const SundialsContext& context)
    : m_vector(N_VNew_Serial(sunindextype(length), context.get())) {
  FREEBOARD_CHECK(m_vector != nullptr, SolverError,
                  "tracer integrator: SUNDIALS N_VNew_Serial(" << length << ") failed");
}

SerialVector::~SerialVector() { N_VDestroy(m_vector); }

ArkodeMemory::ArkodeMemory(void* memory, Module module, const char* create_function)
    : m_memory(memory), m_module(module) {
  check_created(m_memory != nullptr, create_function);
}

ArkodeMemory::~ArkodeMemory() {
  if (m_module == Module::erk_step) ERKStepFree(&m_memory);
  else ARKStepFree(&m_memory);
}

}  // namespace freeboard::scalar
