// The browser tests' tally, printed like the shell tests' `check`: ok/FAIL per condition.
export const failures = [];
let passedCount = 0;

export function check(ok, what) {
  if (ok) ++passedCount;
  else failures.push(what);
  console.log(`${ok ? 'ok' : 'FAIL'}: ${what}`);
}

export function summary() {
  return `${passedCount} passed, ${failures.length} failed`;
}
