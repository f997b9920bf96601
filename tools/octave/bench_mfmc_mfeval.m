function bench_mfmc_mfeval(srcdir, n, repeat)
% BENCH_MFMC_MFEVAL  Rows per second of mfmc_mfeval in one call (not a test: it prints).
%
%   bench_mfmc_mfeval(SRCDIR[, N[, REPEAT]])  N rows (default 1e5) of random MF 6.1 inputs
%   (use mode 111), the shortest of REPEAT (default 5) calls, with one thread and with the
%   default (one per processor), in wall time and in CPU time, against MFeval's rate under Octave 7.3 in one vectorised
%   call, about 2.5e5 rows/s (issue 21; MFeval itself is not part of this repository).
%   Where MFeval is on the path (mfeval.m), it is timed on the same rows as well.
  if nargin < 2
    n = 1e5;
  end
  if nargin < 3
    repeat = 5;
  end
  mfeval_published = 2.5e5;
  tir = fullfile(srcdir, 'tests', 'data', 'tir', 'MagicFormula61_Parameters.tir');
  rand('seed', 7);
  X = [1000 + 5000 * rand(n, 1), 0.4 * rand(n, 1) - 0.2, 0.4 * rand(n, 1) - 0.2, ...
       0.1 * rand(n, 1) - 0.05, zeros(n, 1), 16.7 * ones(n, 1)];
  warning('off', 'mfmc:mfeval:rowWarning');
  mfmc_mfeval(tir, X(1:10, :), 111); % the tyre read once, as a session would
  inner = max(1, round(2e6 / n)); % calls per measurement (10^5 rows: 20 calls)
  printf('%d rows per call, best of %d runs of %d calls (MF 6.1, useMode 111, 30 columns)\n', n, repeat, inner);
  if exist('/proc/loadavg', 'file')
    printf('load average before: %s', fileread('/proc/loadavg')); % a shared machine's share
  end
  % wall time, and the process's CPU time (cputime: what other processes of a shared
  % machine do not add to; with several threads it is their sum)
  for threads = [1 0]
    t = inf;
    c = inf;
    % each measurement is `inner` calls, about 0.2 s: cputime's resolution is coarse
    % against one call of about 20 ms (the rates are per call all the same)
    for k = 1:repeat
      c0 = cputime();
      t0 = tic();
      for j = 1:inner
        mfmc_mfeval(tir, X, 111, struct('threads', threads));
      end
      t = min(t, toc(t0) / inner);
      c = min(c, (cputime() - c0) / inner);
    end
    if threads == 1
      what = '1 thread ';
    else
      what = sprintf('%d threads', nproc());
    end
    printf('mfmc_mfeval, %s: %10.4g rows/s = %6.1f x MFeval''s published %.3g rows/s (wall)\n', ...
           what, n / t, n / t / mfeval_published, mfeval_published);
    printf('             %s: %10.4g rows per CPU second = %6.1f x\n', what, n / c, ...
           n / c / mfeval_published);
  end
  if exist('mfeval', 'file') == 2
    t0 = tic();
    mfeval(tir, X, 111);
    t = toc(t0);
    printf('mfeval (on the path)       : %10.4g rows/s\n', n / t);
  end
end
