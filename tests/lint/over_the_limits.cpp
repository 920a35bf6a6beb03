// Fixture of the lint.function_metrics_catches tests (not compiled into anything): one function of
// cyclomatic complexity 16 (1 + 15 decisions) and one of 61 lines, which the checker must report,
// and one of complexity 15 that it must not.
int complexity_sixteen(int a, int b) {
  int r = 0;
  if (a > 0) ++r;                // 1
  if (a > 1 && b > 1) ++r;       // 2, 3
  if (a > 2 || b > 2) ++r;       // 4, 5
  for (int i = 0; i < a; ++i) {  // 6
    r += i > b ? 1 : 2;          // 7
  }
  while (r > 100) r /= 2;  // 8
  do {
    --r;
  } while (r > 50);  // 9
  switch (b) {
    case 1:  // 10
      ++r;
      break;
    case 2:  // 11
      --r;
      break;
    default:
      break;
  }
  try {
    if (r < 0) throw r;  // 12
  } catch (int) {        // 13
    r = 0;
  }
  if (a == 7) ++r;  // 14
  if (b == 7) ++r;  // 15
  return r;
}

int complexity_fifteen(int a, int b) {
  int r = 0;
  if (a > 0) ++r;                // 1
  if (a > 1 && b > 1) ++r;       // 2, 3
  if (a > 2 || b > 2) ++r;       // 4, 5
  for (int i = 0; i < a; ++i) {  // 6
    r += i > b ? 1 : 2;          // 7
  }
  while (r > 100) r /= 2;  // 8
  do {
    --r;
  } while (r > 50);  // 9
  switch (b) {
    case 1:  // 10
      ++r;
      break;
    case 2:  // 11
      --r;
      break;
    default:
      break;
  }
  if (a == 5) ++r;  // 12
  if (a == 7) ++r;  // 13
  if (b == 7) ++r;  // 14
  return r;
}

int sixty_one_lines(int a) {
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
  a += 1;
}
