1;  % a script file, so that it may define several functions
% The peer of rtmor's sparse path that a user without rtmor would write: a plain low-rank ADI
% (Li & White / Penzl, real shifts only, so symmetric pencils only) for both Gramians of
% E x' = A x + B u, y = C x, and the HSVs from svd(Zo' E Zc).
%   shifts: `count` log-spaced real shifts between the extreme eigenvalues of the pencil
%   (eigs), each factored once (sparse Cholesky, cached) and cycled until the relative residual
%   ||W' W|| / ||B' B|| is below `tol`.
% Usage (octave-cli): source('lradi_hsv.m'); lradi_hsv(folder, tol, count, outfile)
% Prints: seconds to the HSVs (reading excluded), iterations, ranks.
function lradi_hsv(folder, tol, count, outfile)
  A = read_mtx([folder '/A.mtx']); B = read_mtx([folder '/B.mtx']);
  C = read_mtx([folder '/C.mtx']);
  if exist([folder '/E.mtx'], 'file') E = read_mtx([folder '/E.mtx']); else E = speye(size(A)); end
  tic;
  opts.tol = 1e-2; opts.disp = 0;
  lmax = abs(eigs(A, E, 1, 'lm', opts)); lmin = abs(eigs(A, E, 1, 'sm', opts));
  p = -logspace(log10(lmin), log10(lmax), count);
  [Zc, ic] = lradi(A, E, B, p, tol);
  [Zo, io] = lradi(A', E', C', p, tol);   % symmetric pencil: the same factors
  h = svd(full(Zo' * (E * Zc)));
  t = toc;
  f = fopen(outfile, 'w'); fprintf(f, '%.17g\n', h); fclose(f);
  printf('%.3f %d %d %d %d\n', t, ic, io, columns(Zc), columns(Zo));
end
function [Z, it] = lradi(A, E, W, p, tol)
  global cache;
  if isempty(cache) cache = cell(numel(p), 1); end
  n0 = norm(W' * W); Z = zeros(rows(W), 0); it = 0;
  while norm(W' * W) > tol * n0
    j = mod(it, numel(p)) + 1; it = it + 1;
    if isempty(cache{j}) [R, ~, S] = chol(-(A + p(j) * E), 'vector'); cache{j} = {R, S}; end
    R = cache{j}{1}; S = cache{j}{2};
    V = zeros(size(W)); V(S, :) = -(R \ (R' \ W(S, :)));
    W = W - 2 * p(j) * (E * V);
    Z = [Z, sqrt(-2 * p(j)) * V];
    if it > 2000 error('lradi: no convergence'); end
  end
end
function M = read_mtx(file)   % MatrixMarket coordinate or array, real general
  f = fopen(file, 'r'); header = fgetl(f); line = fgetl(f);
  while line(1) == '%' line = fgetl(f); end
  dims = sscanf(line, '%d');
  if strfind(header, 'coordinate')
    v = fscanf(f, '%g', [3, dims(3)]); fclose(f);
    M = sparse(v(1, :), v(2, :), v(3, :), dims(1), dims(2));
  else
    v = fscanf(f, '%g'); fclose(f); M = reshape(v, dims(1), dims(2));
  end
end
