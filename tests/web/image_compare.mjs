// Pixel agreement of two RGBA8 images of the same size: RMSE per colour channel (in 1/255), the
// share of pixels where some colour channel differs by more than 2/255, and how many of those
// lie on an edge (a 4-neighbour differing by more than 32/255 in either image): silhouettes and
// outline bands, where a pixel centre a hair from the curve falls either way. Alpha is not
// compared: both outputs are opaque, and the page shows colour only.
export function compare(a, b, width, height) {
  if (a.length !== width * height * 4 || b.length !== a.length)
    throw new Error(`image sizes differ: ${a.length} and ${b.length} bytes for ${width}x${height}`);
  const squares = [0, 0, 0];
  let off = 0, offOnEdge = 0;
  const step = (img, i, j) => Math.max(...[0, 1, 2].map((c) => Math.abs(img[i + c] - img[j + c])));
  const onEdge = (x, y) => {
    const i = (y * width + x) * 4;
    for (const [dx, dy] of [[1, 0], [-1, 0], [0, 1], [0, -1]]) {
      const nx = x + dx, ny = y + dy;
      if (nx < 0 || ny < 0 || nx >= width || ny >= height) continue;
      const j = (ny * width + nx) * 4;
      if (step(a, i, j) > 32 || step(b, i, j) > 32) return true;
    }
    return false;
  };
  for (let y = 0; y < height; ++y) {
    for (let x = 0; x < width; ++x) {
      const i = (y * width + x) * 4;
      let worst = 0;
      for (let c = 0; c < 3; ++c) {
        const d = a[i + c] - b[i + c];
        squares[c] += d * d;
        worst = Math.max(worst, Math.abs(d));
      }
      if (worst > 2) {
        ++off;
        if (onEdge(x, y)) ++offOnEdge;
      }
    }
  }
  const pixels = width * height;
  const rmse = squares.map((s) => Math.sqrt(s / pixels));
  return { rmse, rmseMax: Math.max(...rmse), offShare: off / pixels,
           offOnEdgeShare: off ? offOnEdge / off : 1, offInteriorShare: (off - offOnEdge) / pixels };
}
