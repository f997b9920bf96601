# cmake -P script: the batch kernel object (src/core/mf6_batch.c) really holds vector code.
# Counts packed-double divisions on 256-bit (AVX2) and 512-bit (AVX-512) registers in the
# disassembly: each kernel divides in every lane (the atan and tan quotients, the Magic
# Formula's B = K/(C D)), so none means the loop was not vectorised.  And it requires that
# the object calls nothing: a stage or vmath kernel left out of line is called once per
# lane (it happened once: vm_pow, and the batch fell from 5.4 to 1.1 M points/s while the
# results stayed right).  Then the x86-64-v3 scalar entries (src/core/mf6_scalar_v3.c),
# where built: the curves of one point must run as AVX2 vector code (packed divisions on
# ymm), which is what makes that build faster than the baseline one.  The motorcycle form's
# batch kernels (src/core/mc_batch.c, the whole point) are held to the same two rules as
# mf6_batch.c, each of the four loops on its own, and its
# x86-64-v3 scalar entries (src/core/mc_scalar_v3.c) to the rule of mf6_scalar_v3.c.
# -D OBJDUMP, -D OBJS (the core's objects, separated by '|').
string(REPLACE "|" ";" objs "${OBJS}")
set(obj "")
set(obj_v3 "")
set(obj_mc "")
set(obj_mc_v3 "")
foreach(o ${objs})
  if(o MATCHES "mf6_batch\\.c\\.o(bj)?$")
    set(obj ${o})
  elseif(o MATCHES "mf6_scalar_v3\\.c\\.o(bj)?$")
    set(obj_v3 ${o})
  elseif(o MATCHES "mc_batch\\.c\\.o(bj)?$")
    set(obj_mc ${o})
  elseif(o MATCHES "mc_scalar_v3\\.c\\.o(bj)?$")
    set(obj_mc_v3 ${o})
  endif()
endforeach()
if(NOT obj OR NOT obj_v3 OR NOT obj_mc OR NOT obj_mc_v3)
  message(FATAL_ERROR "the objects of mf6_batch.c, mf6_scalar_v3.c, mc_batch.c and "
                      "mc_scalar_v3.c are not among ${OBJS}")
endif()
# The disassembly of object file o into variable out.
function(disassemble o out)
  execute_process(COMMAND ${OBJDUMP} -d --no-show-raw-insn ${o} OUTPUT_VARIABLE text
                  RESULT_VARIABLE rc)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${OBJDUMP} failed on ${o}")
  endif()
  set(${out} "${text}" PARENT_SCOPE)
endfunction()

# The number of packed double divisions on register class reg (ymm, zmm) in text.
function(count_packed_divisions text reg out)
  string(REGEX MATCHALL "vdivpd[^\n]*%${reg}" hits "${text}")
  list(LENGTH hits n)
  set(${out} ${n} PARENT_SCOPE)
endfunction()

disassemble(${obj} asm)
count_packed_divisions("${asm}" ymm n_ymm)
count_packed_divisions("${asm}" zmm n_zmm)
message("mf6_batch.c: ${n_ymm} packed divisions on ymm (AVX2), ${n_zmm} on zmm (AVX-512)")
# kernels per instruction set (<mf61_111_avx2> ...), or one set for a build that itself
# targets AVX2 or more (<mf61_111_native>)
if(asm MATCHES "<mf61_111_native>:")
  if(n_ymm EQUAL 0 AND n_zmm EQUAL 0)
    message(FATAL_ERROR "the batch kernel is not vectorised")
  endif()
elseif(n_ymm EQUAL 0 OR n_zmm EQUAL 0)
  message(FATAL_ERROR "the batch kernel is not vectorised for AVX2 and AVX-512")
endif()
string(REGEX MATCHALL "\n[ \t]*[0-9a-f]+:[ \t]+call[^\n]*" calls "${asm}")
list(LENGTH calls n_calls)
message("mf6_batch.c: ${n_calls} call instructions")
if(NOT n_calls EQUAL 0)
  message(FATAL_ERROR "the batch kernel calls out of line (not all inlined):${calls}")
endif()

# An x86-64-v3 copy of scalar entries (object o, named name) must hold AVX2 vector code
# (packed ymm divisions) where it is built.  The copy exists exactly where its batch has
# kernels per instruction set (gcc on x86-64, a build for a smaller instruction set than
# AVX2: batch_asm holds the symbol avx2_symbol); its functions may be inlined away, so the
# batch's layout, not a symbol of the copy, says whether to expect it.
function(check_v3_copy o name batch_asm avx2_symbol)
  if(batch_asm MATCHES "<${avx2_symbol}>:")
    disassemble(${o} asm_copy)
    count_packed_divisions("${asm_copy}" ymm n)
    message("${name}: ${n} packed divisions on ymm (AVX2)")
    if(n EQUAL 0)
      message(FATAL_ERROR "${name}: the x86-64-v3 scalar entries are not vectorised")
    endif()
  else()
    message("${name}: no x86-64-v3 copy in this build (compiler, target or -march)")
  endif()
endfunction()

# the curves of one point (src/core/mf6.h)
check_v3_copy(${obj_v3} mf6_scalar_v3.c "${asm}" mf61_111_avx2)

# The motorcycle form's kernels (the whole point: stages, limits, form, rolling resistance,
# transfer): each of the four loops (steady state and wheel level, legacy and improved
# model) must hold packed divisions (its B = K/(C D) quotients, the atan kernels) on the
# registers of each instruction set it is built for, and the object no call.
# The text of function name in the disassembly text (up to the blank line after it).
function(function_text text name out)
  string(FIND "${text}" "<${name}>:" at)
  if(at EQUAL -1)
    set(${out} "" PARENT_SCOPE)
    return()
  endif()
  string(SUBSTRING "${text}" ${at} -1 rest)
  string(FIND "${rest}" "\n\n" end)
  if(NOT end EQUAL -1)
    string(SUBSTRING "${rest}" 0 ${end} rest)
  endif()
  set(${out} "${rest}" PARENT_SCOPE)
endfunction()
disassemble(${obj_mc} asm_mc)
if(asm_mc MATCHES "<mc_steady_legacy_native>:")
  set(mc_sets "native:ymm|zmm") # one set for a build that itself targets AVX2 or more
else()
  set(mc_sets "avx2:ymm" "avx512:zmm")
endif()
foreach(kernel mc_steady_legacy mc_steady_improved mc_wheel_legacy mc_wheel_improved)
  foreach(set ${mc_sets})
    string(REGEX REPLACE ":.*$" "" suffix "${set}")
    string(REGEX REPLACE "^[^:]*:" "" reg "${set}")
    function_text("${asm_mc}" ${kernel}_${suffix} body)
    if(body STREQUAL "")
      message(FATAL_ERROR "mc_batch.c: no function ${kernel}_${suffix}")
    endif()
    string(REGEX MATCHALL "vdivpd[^\n]*%(${reg})" hits "${body}")
    list(LENGTH hits n)
    message("mc_batch.c: ${kernel}_${suffix}: ${n} packed divisions on ${reg}")
    if(n EQUAL 0)
      message(FATAL_ERROR "the motorcycle batch kernel ${kernel}_${suffix} is not vectorised")
    endif()
  endforeach()
endforeach()
string(REGEX MATCHALL "\n[ \t]*[0-9a-f]+:[ \t]+call[^\n]*" calls_mc "${asm_mc}")
list(LENGTH calls_mc n_calls_mc)
message("mc_batch.c: ${n_calls_mc} call instructions")
if(NOT n_calls_mc EQUAL 0)
  message(FATAL_ERROR "the motorcycle batch kernel calls out of line:${calls_mc}")
endif()

# The motorcycle form's x86-64-v3 scalar entries: the rounds of one point (mc_curves in
# src/core/mf_mc.c).
check_v3_copy(${obj_mc_v3} mc_scalar_v3.c "${asm_mc}" mc_steady_legacy_avx2)
