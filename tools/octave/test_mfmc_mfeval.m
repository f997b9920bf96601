function test_mfmc_mfeval(srcdir, cli)
% TEST_MFMC_MFEVAL  Tests of the MEX function mfmc_mfeval under Octave (ctest octave_test).
%
%   test_mfmc_mfeval(SRCDIR, CLI)  SRCDIR: the source tree; CLI: the mfmc program ('' to
%   skip the rows that compare with `mfmc eval`).  Rows have ids (oct 1.x: MFeval's
%   reference data, oct 2.x: errors, oct 3.x: options and behaviour).  Prints one line per
%   row and "N passed, M failed"; exits with status 1 when a row failed.
  if nargin < 2
    cli = '';
  end
  tir = fullfile(srcdir, 'tests', 'data', 'tir');
  ref = fullfile(srcdir, 'tests', 'data', 'mfeval');
  front = fullfile(srcdir, 'data', 'front_120_70_ZR17.tir');
  mf61 = fullfile(tir, 'MagicFormula61_Parameters.tir');
  npass = 0;
  nfail = 0;

  % ---- oct 1: MFeval 4.3.1's outputs (tests/data/mfeval/README.md), 1e-9 --------------------
  % every column but iKya (29): |mfmc - MFeval| <= 1e-9 max(|MFeval|, 1e-3 max|column|),
  % as tests/test_core_mf6_mfeval.c; a NaN reference (turn slip quirk) needs a finite value
  refs = {
    'oct 1.1', 'MagicFormula61_Parameters.tir', 'grid_in.csv', 'mf61_grid_111_out.csv', 111
    'oct 1.2', 'MagicFormula61_Parameters.tir', 'grid_in.csv', 'mf61_grid_211_out.csv', 211
    'oct 1.3', 'MagicFormula62_Parameters.tir', 'grid_in.csv', 'mf62_grid_111_out.csv', 111
    'oct 1.4', 'MagicFormula52_Parameters.tir', 'grid_in.csv', 'mf52_grid_111_out.csv', 111
    'oct 1.5', 'MagicFormula61_Parameters.tir', 'ts61_in.csv', 'mf61_ts_112_out.csv', 112
    'oct 1.6', 'MagicFormula61_Parameters.tir', 'po_in.csv', 'mf61_po_111_out.csv', 111
    'oct 1.7', 'MagicFormula62_Parameters.tir', 'po_in.csv', 'mf62_po_211_out.csv', 211
  };
  warning('off', 'mfmc:mfeval:rowWarning');
  warning('off', 'mfmc:mfeval:tirWarning');
  for k = 1:rows(refs)
    x = dlmread(fullfile(ref, refs{k, 3}), ',', 1, 0);
    want = dlmread(fullfile(ref, refs{k, 4}), ',', 1, 0);
    got = mfmc_mfeval(fullfile(tir, refs{k, 2}), x, refs{k, 5});
    finite = isfinite(want);
    scale = zeros(1, 30);
    for c = 1:30
      m = max(abs(want(finite(:, c), c)));
      if isempty(m) || m == 0
        m = 1e3;
      end
      scale(c) = 1e-3 * m;
    end
    rel = abs(got - want) ./ max(abs(want), repmat(scale, rows(want), 1));
    rel(~finite) = 0;
    rel(:, 29) = 0; % iKya: a difference between rows in MFeval
    [worst, at] = max(rel(:));
    ok = isequal(size(got), size(want)) && worst <= 1e-9 && all(isfinite(got(:)));
    [r, c] = ind2sub(size(rel), at);
    report(refs{k, 1}, ok, sprintf('%s %d rows, worst rel %.2e (row %d, column %d)', ...
                                   refs{k, 4}, rows(x), worst, r, c));
  end

  % ---- oct 2: errors carry the library's message ---------------------------------------
  bad = [4000 0 0.1 0 0 16.7; 4000 0 NaN 0 0 16.7];
  errs = {
    'oct 2.1', @() mfmc_mfeval(mf61, bad, 111), 'mfmc:mfeval:eval', 'row 2'
    'oct 2.2', @() mfmc_mfeval(mf61, bad(1, :), 113), 'mfmc:mfeval:useMode', '113'
    'oct 2.3', @() mfmc_mfeval(mf61, bad(1, 1:5), 111), 'mfmc:mfeval:inputs', '5 columns'
    'oct 2.4', @() mfmc_mfeval('no/such.tir', bad(1, :), 111), 'mfmc:mfeval:tir', 'no/such.tir'
    'oct 2.5', @() mfmc_mfeval(mf61, bad(1, :), 111, struct('model', 'round')), 'mfmc:mfeval:opts', 'round'
    'oct 2.6', @() mfmc_mfeval(fullfile(tir, 'MagicFormula52_Parameters.tir'), bad(1, :), 111, struct('strict', true)), 'mfmc:mfeval:tir', 'MagicFormula52_Parameters.tir:'
    'oct 2.7', @() mfmc_mfeval(front, bad(1, :), 111, struct('model', 'standard')), 'mfmc:mfeval:eval', 'standard'
    'oct 2.8', @() mfmc_mfeval(mf61, bad(1, :), 111, struct('colour', 'red')), 'mfmc:mfeval:opts', 'colour'
    'oct 2.9', @() mfmc_mfeval(mf61, single(bad(1, :)), 111), 'mfmc:mfeval:inputs', 'double'
    'oct 2.10', @() mfmc_mfeval(42, bad(1, :), 111), 'mfmc:mfeval:tir', 'struct'
  };
  for k = 1:rows(errs)
    try
      errs{k, 2}();
      report(errs{k, 1}, false, 'no error');
    catch e
      ok = strcmp(e.identifier, errs{k, 3}) && ~isempty(strfind(e.message, errs{k, 4}));
      report(errs{k, 1}, ok, sprintf('%s: %s', e.identifier, e.message));
    end
  end

  % ---- oct 3: options and behaviour ----------------------------------------------------
  % 3.1 a clipped row warns (the causes in the library's words), the extra output flags it
  warning('on', 'mfmc:mfeval:rowWarning');
  lastwarn('');
  [o, e] = mfmc_mfeval(mf61, [4000 0 0.1 0 0 16.7; 4000 0 1.2 0 0 16.7], 111);
  [msg, id] = lastwarn();
  warning('off', 'mfmc:mfeval:rowWarning');
  ok = strcmp(id, 'mfmc:mfeval:rowWarning') && ~isempty(strfind(msg, 'row 2')) && ...
       ~isempty(strfind(msg, 'ALPMAX')) && isequal(e.status, int32([0; 1])) && ...
       bitand(e.flags(2), 1024) ~= 0 && bitand(e.flags(1), 2) == 0;
  report('oct 3.1', ok, msg);

  % 3.2 the extra output: every other field of mfmc_result, N x 1 each
  names = fieldnames(e);
  ok = numel(names) == 24 && strcmp(names{1}, 'Fxc') && strcmp(names{13}, 'h') && ...
       all(cellfun(@(f) isequal(size(e.(f)), [2 1]), names));
  report('oct 3.2', ok, sprintf('%d fields: %s ... %s', numel(names), names{1}, names{end}));

  % 3.3 / 3.4 the motorcycle models give the doubles of `mfmc eval` (every column)
  x = [800 0 0.02 0.2 0 20; 1600 0.05 -0.05 0.7 0 25; 2500 -0.1 0.09 -0.35 0 10];
  models = {'oct 3.3', 'legacy'; 'oct 3.4', 'improved'};
  for k = 1:rows(models)
    [o, e] = mfmc_mfeval(front, x, 111, struct('model', models{k, 2}));
    if isempty(cli)
      report(models{k, 1}, true, 'skipped: no mfmc program given');
      continue;
    end
    in = [tempname() '.csv'];
    out = [tempname() '.csv'];
    fid = fopen(in, 'w');
    fprintf(fid, 'Fz,kappa,alpha,gamma,Vx\n');
    fprintf(fid, '%.17g,%.17g,%.17g,%.17g,%.17g\n', x(:, [1 2 3 4 6])');
    fclose(fid);
    [st, txt] = system(sprintf('"%s" eval --tir "%s" --in "%s" --out "%s" --model %s', ...
                               cli, front, in, out, models{k, 2}));
    c = dlmread(out, ',', 1, 0);
    delete(in);
    delete(out);
    ok = st == 0 && isequal(o, c(:, 1:30)) && isequal(e.Mxc, c(:, 34)) && ...
         isequal(e.h, c(:, 43)) && isequal(double(e.flags), c(:, 44));
    report(models{k, 1}, ok, sprintf('%s: %d rows, 44 columns as mfmc eval', models{k, 2}, rows(x)));
  end

  % 3.5 the side: the file is RIGHT; mounted left, alpha and gamma mirrored give -Fy, -Mz
  x = [4000 0.05 0.05 0.02 0 16.7];
  r = mfmc_mfeval(mf61, x, 111, struct('side', 'right'));
  l = mfmc_mfeval(mf61, x .* [1 1 -1 -1 1 1], 111, struct('side', 'left'));
  ok = isequal(r(:, 1), l(:, 1)) && abs(r(2) + l(2)) <= 1e-12 * abs(r(2)) && ...
       abs(r(6) + l(6)) <= 1e-12 * abs(r(6));
  report('oct 3.5', ok, sprintf('Fy right %.6g, left %.6g', r(2), l(2)));

  % 3.6 a struct of .tir keys (MFeval's readTIR form) is the same tyre as its file
  s = tir_struct(mf61);
  x = dlmread(fullfile(ref, 'grid_in.csv'), ',', 1, 0);
  ok = isequal(mfmc_mfeval(s, x, 111), mfmc_mfeval(mf61, x, 111));
  report('oct 3.6', ok, sprintf('%d fields', numel(fieldnames(s))));

  % 3.7 threads: the same doubles from one thread and from several
  n = 100000;
  X = [1000 + 5000 * rand(n, 1), 0.4 * rand(n, 1) - 0.2, 0.4 * rand(n, 1) - 0.2, ...
       0.1 * rand(n, 1) - 0.05, zeros(n, 1), 16.7 * ones(n, 1)];
  a = mfmc_mfeval(mf61, X, 111, struct('threads', 1));
  b = mfmc_mfeval(mf61, X, 111, struct('threads', 4));
  report('oct 3.7', isequal(a, b), sprintf('%d rows, 1 and 4 threads', n));

  % 3.8 the kept tyre follows its file: a changed file is read again
  f = [tempname() '.tir'];
  copyfile(mf61, f);
  a = mfmc_mfeval(f, [4000 0 0.05 0 0 16.7], 111);
  txt = fileread(f);
  txt = regexprep(txt, '(?m)^LMUY\s*=\s*[^\n$]*', 'LMUY = 0.5');
  pause(1.1); % a new modification time
  fid = fopen(f, 'w');
  fputs(fid, txt);
  fclose(fid);
  b = mfmc_mfeval(f, [4000 0 0.05 0 0 16.7], 111);
  delete(f);
  report('oct 3.8', abs(b(2)) < abs(a(2)) && abs(b(2)) > 0, sprintf('Fy %.6g -> %.6g', a(2), b(2)));

  % 3.9 no rows: an empty 0 x 30
  report('oct 3.9', isequal(size(mfmc_mfeval(mf61, zeros(0, 6), 111)), [0 30]), '0 x 30');

  % 3.10 P and omega columns: an all-zero omega column is estimated, as MFeval does
  a = mfmc_mfeval(mf61, [4000 0.1 0.05 0 0 16.7], 111);
  b = mfmc_mfeval(mf61, [4000 0.1 0.05 0 0 16.7 0 0], 111);
  c = mfmc_mfeval(mf61, [4000 0.1 0.05 0 0 16.7 0 40], 111);
  report('oct 3.10', isequal(a, b) && c(19) == 40 && a(19) ~= 40, ...
         sprintf('omega %.6g, %.6g, %.6g', a(19), b(19), c(19)));

  % 3.11 each call's output is an array of its own (under Octave it is made by zeros, not
  % copied: output_matrix in mfmc_mfeval.c): a later call, of the same size or in place of
  % a copy, leaves an earlier result and Octave's own zeros as they were
  x1 = [4000 0.1 0.05 0 0 16.7; 3000 -0.05 -0.1 0.02 0 10];
  x2 = [5000 0 0.2 -0.03 0 20; 2000 0.15 0 0 0 5];
  a = mfmc_mfeval(mf61, x1, 111);
  keep = a + 0;
  b = mfmc_mfeval(mf61, x2, 111);
  c = a;
  d = mfmc_mfeval(mf61, x1, 111);
  z = zeros(2, 30);
  ok = isequal(a, keep) && isequal(c, keep) && isequal(d, keep) && ~isequal(b, keep) && ...
       all(z(:) == 0) && all(isfinite(b(:)));
  report('oct 3.11', ok, sprintf('Fy %.6g kept after a call giving %.6g', a(1, 2), b(1, 2)));

  printf('%d passed, %d failed\n', npass, nfail);
  if nfail
    exit(1);
  end

  function report(id, ok, what)
    if ok
      npass = npass + 1;
      printf('ok   %-8s %s\n', id, what);
    else
      nfail = nfail + 1;
      printf('FAIL %-8s %s\n', id, what);
    end
  end
end

function s = tir_struct(path)
% The numeric KEY = value lines of an SI .tir file and its TYRESIDE, as a struct.
  s = struct();
  for line = strsplit(fileread(path), "\n")
    t = regexp(line{1}, '^\s*([A-Za-z_][A-Za-z0-9_]*)\s*=\s*([^$!]*)', 'tokens', 'once');
    if isempty(t)
      continue;
    end
    v = str2double(strtrim(t{2}));
    if ~isnan(v)
      s.(upper(t{1})) = v;
    elseif strcmpi(t{1}, 'TYRESIDE')
      s.TYRESIDE = strrep(strtrim(t{2}), '''', '');
    end
  end
end
