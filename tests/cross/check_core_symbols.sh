#!/bin/sh
# Fails if any object in a core/ static library references a C-library transcendental function
# (their bits differ between glibc and newlib: DESIGN.md §5) or the heap (core allocates nothing).
#   usage: check_core_symbols.sh NM ARCHIVE...
set -eu
nm_tool=$1; shift
forbidden_math='sinf|cosf|tanf|asinf|acosf|atanf|atan2f|expf|exp2f|expm1f|logf|log2f|log10f|log1pf|powf|sinhf|coshf|tanhf|cbrtf|hypotf|sincosf|sin|cos|tan|asin|acos|atan|atan2|exp|exp2|expm1|log|log2|log10|log1p|pow|sinh|cosh|tanh|cbrt|hypot|sincos'
forbidden_heap='malloc|calloc|realloc|free|_Znwj|_Znwm|_Znaj|_Znam|_ZnwjRKSt9nothrow_t|_ZnwmRKSt9nothrow_t'
status=0
for archive in "$@"; do
  undefined=$("$nm_tool" -u "$archive" | awk '{print $NF}' | sort -u)
  bad_math=$(printf '%s\n' "$undefined" | grep -E "^($forbidden_math)$" || true)
  bad_heap=$(printf '%s\n' "$undefined" | grep -E "^($forbidden_heap)$" || true)
  if [ -n "$bad_math" ]; then echo "FAIL: $archive references libm transcendentals: $bad_math"; status=1; fi
  if [ -n "$bad_heap" ]; then echo "FAIL: $archive references the heap: $bad_heap"; status=1; fi
  if [ -z "$bad_math$bad_heap" ]; then
    echo "OK: $archive: $(printf '%s\n' "$undefined" | grep -c . ) undefined symbols, none forbidden"
  fi
done
exit $status
