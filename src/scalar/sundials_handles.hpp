// SUNDIALS handles: RAII owners of the SUNDIALS 6.x objects the tracer integrator uses, and the one
// return-code check.
//
// Each class owns exactly one object (context, serial vector, ARKODE memory, linear solver, Butcher
// table), frees it in its destructor and cannot be copied, so no path leaks. Members of an owner must be
// declared context first and ARKODE memory last, so that destruction frees the integrator before the
// objects it refers to. Every SUNDIALS call goes through check_sundials, which throws SolverError naming
// the function and its return code (docs/model.md §19 for the schemes).
#pragma once

#include <cstdio>  // arkode_butcher.h names FILE without including stdio

#include <arkode/arkode_butcher.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_linearsolver.h>

namespace freeboard::scalar {

// Throws SolverError when `code` < 0 (SUNDIALS failures are negative, warnings positive).
void check_sundials(int code, const char* function);
// Throws SolverError naming `create_function` unless `is_created`.
void check_created(bool is_created, const char* create_function);

class SundialsContext {
 public:
  SundialsContext();
  ~SundialsContext();
  SundialsContext(const SundialsContext&) = delete;
  SundialsContext& operator=(const SundialsContext&) = delete;
  SUNContext get() const { return m_context; }

 private:
  SUNContext m_context = nullptr;
};

class SerialVector {
 public:
  SerialVector(long length, const SundialsContext& context);
  ~SerialVector();
  SerialVector(const SerialVector&) = delete;
  SerialVector& operator=(const SerialVector&) = delete;
  N_Vector get() const { return m_vector; }
  double* data() const { return N_VGetArrayPointer(m_vector); }

 private:
  N_Vector m_vector = nullptr;
};

// ARKODE memory of one stepper module, freed by that module's free function.
class ArkodeMemory {
 public:
  enum class Module { erk_step, ark_step };
  ArkodeMemory(void* memory, Module module, const char* create_function);
  ~ArkodeMemory();
  ArkodeMemory(const ArkodeMemory&) = delete;
  ArkodeMemory& operator=(const ArkodeMemory&) = delete;
  void* get() const { return m_memory; }

 private:
  void* m_memory = nullptr;
  Module m_module;
};

// An owner of one object that `create_function` returned (null when it failed, which throws
// SolverError naming it), released by `release`.
template <class Handle, auto release>
class CreatedObject {
 public:
  CreatedObject(Handle handle, const char* create_function) : m_handle(handle) {
    check_created(handle != nullptr, create_function);
  }
  ~CreatedObject() { release(m_handle); }
  CreatedObject(const CreatedObject&) = delete;
  CreatedObject& operator=(const CreatedObject&) = delete;
  Handle get() const { return m_handle; }

 private:
  Handle m_handle;
};

using LinearSolver = CreatedObject<SUNLinearSolver, SUNLinSolFree>;
using ButcherTable = CreatedObject<ARKodeButcherTable, ARKodeButcherTable_Free>;

}  // namespace freeboard::scalar
