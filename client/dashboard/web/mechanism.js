// The mechanism drawn to scale in SVG from q(t) = (phi1, L1, phi7) and the
// run's resolved geometry, as docs/model.md "Bodies and coordinates" defines
// it (x down, y horizontal; SVG x = y, SVG y = x, 1 m = 100 units):
//   O1 = (0, 0), O3 = (0, b1), O5 = (0, b1 + b2) with b1 -= Db, b2 += Db;
//   O2 = L1 (cos phi1, sin phi1), e = (-sin phi7, cos phi7), n = (cos phi7, sin phi7);
//   O4 = O2 + b1 e, O6 = O2 + (b1 + b2) e;  L2 = |O4 - O3|, L3 = |O6 - O5|.
// Each member k is drawn along its true direction with its stretch
// s_k = L_k - l_k exaggerated STRETCH_FACTOR times (drawn length
// l_k + STRETCH_FACTOR s_k; l2 includes Dl). The plate is drawn rigid at its
// true angle phi7 from member 1's drawn end, as a rectangle O2..O6 of depth
// 2 b4 (the paper gives the plate only by its hinges and S4 = O2 + b3 e + b4 n).

export const STRETCH_FACTOR = 1000;
const M = 100;  // SVG units per metre
const NS = "http://www.w3.org/2000/svg";

function el(name, attrs) {
  const e = document.createElementNS(NS, name);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  return e;
}
const f = v => v.toFixed(5);

export function geometryOf(resolved) {
  const m = (resolved && resolved.model) || {};
  const plate = m.plate || {};
  const dl = m.delta_l_m || 0, db = m.delta_b_m || 0;
  const link = k => m["link" + k] || {};
  return {
    b1: (plate.b1_m ?? 1) - db, b2: (plate.b2_m ?? 1) + db, b3: plate.b3_m ?? 1, b4: plate.b4_m ?? 0.5,
    l: [link(1).length_m ?? 1, (link(2).length_m ?? 1) + dl, link(3).length_m ?? 1],
  };
}

// Positions (model frame, metres) of the drawn mechanism at q.
export function pose(g, phi1, L1, phi7) {
  const ground = [[0, 0], [0, g.b1], [0, g.b1 + g.b2]];
  const O2 = [L1 * Math.cos(phi1), L1 * Math.sin(phi1)];
  const e = [-Math.sin(phi7), Math.cos(phi7)], n = [Math.cos(phi7), Math.sin(phi7)];
  const plateHinges = [O2, [O2[0] + g.b1 * e[0], O2[1] + g.b1 * e[1]],
                       [O2[0] + (g.b1 + g.b2) * e[0], O2[1] + (g.b1 + g.b2) * e[1]]];
  const members = ground.map((G, k) => {
    const d = [plateHinges[k][0] - G[0], plateHinges[k][1] - G[1]];
    const L = Math.hypot(d[0], d[1]);
    const stretch = L - g.l[k];
    const drawn = g.l[k] + STRETCH_FACTOR * stretch;
    return { from: G, to: [G[0] + drawn * d[0] / L, G[1] + drawn * d[1] / L], stretch };
  });
  const A = members[0].to;   // the plate hangs from member 1's drawn end
  const span = g.b1 + g.b2, depth = 2 * g.b4;
  const corner = (a, b) => [A[0] + a * e[0] + b * n[0], A[1] + a * e[1] + b * n[1]];
  const plate = [corner(0, 0), corner(span, 0), corner(span, depth), corner(0, depth)];
  const hinges = [A, corner(g.b1, 0), corner(span, 0)];
  return { members, plate, hinges };
}

export class Mechanism {
  constructor(svg, note) {
    this.svg = svg;
    svg.append(el("line", { x1: -40, y1: 0, x2: 240, y2: 0, stroke: "#556", "stroke-width": 1.2 }));
    for (let k = 0; k < 14; ++k) {
      svg.append(el("line", { x1: -40 + 20 * k, y1: 0, x2: -50 + 20 * k, y2: -8, stroke: "#889", "stroke-width": 0.8 }));
    }
    this.plate = el("polygon", { id: "m-plate", fill: "#c9d6ea", stroke: "#1d2330", "stroke-width": 1 });
    svg.append(this.plate);
    this.links = [1, 2, 3].map(k => {
      const line = el("line", { id: "m-link" + k, stroke: "#1d2330", "stroke-width": 3, "stroke-linecap": "round" });
      svg.append(line);
      return line;
    });
    this.hinges = [];
    for (let j = 1; j <= 6; ++j) {
      const c = el("circle", { id: "m-hinge" + j, r: 3.2, fill: "#fff", stroke: "#1d2330", "stroke-width": 1.2 });
      svg.append(c);
      this.hinges.push(c);
    }
    this.label = el("text", { x: -55, y: 224, "font-size": 11, fill: "#445" });
    svg.append(this.label);
    note.textContent = `To scale (1 m = 100 units). Member stretch exaggerated ${STRETCH_FACTOR}x; ` +
      "red = tension, blue = compression. The plate is drawn rigid at its angle phi7.";
    this.geometry = geometryOf(null);
  }

  setGeometry(resolved) { this.geometry = geometryOf(resolved); }

  draw(t, phi1, L1, phi7) {
    const p = pose(this.geometry, phi1, L1, phi7);
    const sv = ([x, y]) => [y * M, x * M];
    p.members.forEach((m, k) => {
      const [x1, y1] = sv(m.from), [x2, y2] = sv(m.to);
      const line = this.links[k];
      line.setAttribute("x1", f(x1)); line.setAttribute("y1", f(y1));
      line.setAttribute("x2", f(x2)); line.setAttribute("y2", f(y2));
      line.setAttribute("stroke", m.stretch > 0 ? "#c0392b" : m.stretch < 0 ? "#2c5fb3" : "#1d2330");
      const [gx, gy] = sv(m.from);
      this.hinges[2 * k].setAttribute("cx", f(gx)); this.hinges[2 * k].setAttribute("cy", f(gy));
      const [hx, hy] = sv(p.hinges[k]);
      this.hinges[2 * k + 1].setAttribute("cx", f(hx)); this.hinges[2 * k + 1].setAttribute("cy", f(hy));
    });
    this.plate.setAttribute("points", p.plate.map(c => sv(c).map(f).join(",")).join(" "));
    this.svg.dataset.t = String(t);
    this.label.textContent = `t = ${t.toFixed(3)} s   phi1 = ${(phi1 * 180 / Math.PI).toFixed(4)} deg   ` +
      `phi7 = ${(phi7 * 180 / Math.PI).toFixed(4)} deg`;
  }
}
