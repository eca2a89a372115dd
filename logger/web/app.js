// The plant page: measured against predicted flow and power, speed and suggested speed, events,
// table provenance, diagnosis and bus statistics, from auger's JSON API and live stream.
// Plain SVG drawn here (no plotting library): nothing to vendor, nothing fetched from outside.
'use strict';

const SVGNS = 'http://www.w3.org/2000/svg';
const PLOTS = [
  { id: 'flow', title: 'Flow Q (t/h)', meas: 'Q_tph', pred: 'Q_pred_tph', band: 'Q_band_tph',
    legend: [['meas', 'measured'], ['pred', 'predicted'], ['band', 'residual band']] },
  { id: 'power', title: 'Power P (kW)', meas: 'P_kW', pred: 'P_pred_kW', band: 'P_band_kW',
    legend: [['meas', 'measured'], ['pred', 'predicted'], ['band', 'residual band']] },
  { id: 'speed', title: 'Speed n (rpm)', meas: 'n_rpm', sugg: 'n_suggested_rpm',
    legend: [['meas', 'speed'], ['sugg', 'suggested']] },
];
const MARGIN = { left: 56, right: 14, top: 30, bottom: 22 };
const BUS_KINDS = new Set(['bus_error', 'bus_off', 'error_passive', 'error_warning', 'error_active', 'restart',
  'rx_overflow', 'interface_down', 'interface_up']);
const INFO_KINDS = new Set(['config', 'start', 'stop', 'log_issues']);

const state = {
  status: null,
  span: null,            // [first, last] of the stored samples
  view: null,            // [from, to] shown
  data: null,            // the last /api/samples answer, times absolute
  events: [],
  follow: false,
  fetchTimer: null,
  fetchSeq: 0,
  renders: 0,
};

const params = new URLSearchParams(location.search);

function $(id) { return document.getElementById(id); }
function el(name, attrs, parent) {
  const e = document.createElementNS(SVGNS, name);
  for (const k in attrs) e.setAttribute(k, attrs[k]);
  if (parent) parent.appendChild(e);
  return e;
}
function fmt(v, digits) { return v === null || v === undefined || !isFinite(v) ? '\u2013' : Number(v).toFixed(digits); }
function utc(t, withDate) {
  const s = new Date(t * 1000).toISOString();
  return withDate ? s.slice(0, 10) + ' ' + s.slice(11, 19) : s.slice(11, 19);
}
function kindClass(kind) { return BUS_KINDS.has(kind) ? 'bus' : INFO_KINDS.has(kind) ? 'info' : ''; }

async function getJson(path) {
  const r = await fetch(path, { cache: 'no-store', credentials: 'same-origin' });
  if (!r.ok) throw new Error(path + ': ' + r.status);
  return r.json();
}

// ---- status cards -------------------------------------------------------------------------
function kvTable(table, rows) {
  table.textContent = '';
  for (const [k, v] of rows) {
    const tr = document.createElement('tr');
    const a = document.createElement('td'); a.textContent = k;
    const b = document.createElement('td'); b.textContent = v;
    tr.append(a, b); table.appendChild(tr);
  }
}

function showStatus(st) {
  state.status = st;
  const p = st.plant || {};
  $('plant-name').textContent = p.name || 'auger';
  if (p.D_mm) $('plant-geometry').textContent = `D ${p.D_mm} mm, d ${p.d_mm} mm, s ${p.s_mm} mm, L ${p.L_m} m`;
  const sugg = st.suggested_speed;
  const s = $('suggested-speed');
  s.textContent = sugg ? fmt(sugg.n_rpm, 1) + ' rpm' : 'none';
  s.dataset.value = sugg ? String(sugg.n_rpm) : '';
  const ls = st.latest_sample;
  $('current-speed').textContent = ls ? fmt(ls.n_rpm, 1) + ' rpm' : '\u2013';
  $('required-flow').textContent = p.required_flow_tph ? p.required_flow_tph + ' t/h' : '\u2013';
  const ev = st.latest_event;
  const le = $('latest-event');
  le.textContent = ev ? ev.kind + ': ' + ev.detail : 'none';
  le.dataset.kind = ev ? ev.kind : '';
  $('latest-event-time').textContent = ev ? utc(ev.t_s, true) + ' UTC' : '';
  const bus = st.bus || {};
  const rows = [['frames/s', fmt(bus.frames_per_s, 1)], ['frames', String(bus.frames ?? '\u2013')],
    ['error frames', String(bus.error_frames ?? '\u2013')], ['dropped', String(bus.frames_dropped ?? 0)]];
  if (bus.error_counters) rows.push(['error counters', `tx ${bus.error_counters.tx}, rx ${bus.error_counters.rx}`]);
  if (bus.state) rows.push(['bus state', bus.state.kind + ' at ' + utc(bus.state.t_s)]);
  const kinds = bus.events_by_kind || {};
  const busEvents = Object.keys(kinds).filter((k) => BUS_KINDS.has(k)).map((k) => `${k} ${kinds[k]}`);
  if (busEvents.length) rows.push(['bus events', busEvents.join(', ')]);
  if (bus.live) for (const k in bus.live) rows.push(['live ' + k, String(bus.live[k])]);
  kvTable($('bus-stats'), rows);
  const t = st.table || {};
  $('table-path').textContent = t.path || '(none)';
  const prov = [];
  if (t.error) prov.push(['error', t.error]);
  for (const k in (t.provenance || {})) prov.push([k, t.provenance[k]]);
  for (const a of (t.axes || [])) prov.push(['axis ' + a.name, `${a.from} \u2013 ${a.to} (${a.points})`]);
  kvTable($('table-provenance'), prov.slice(0, 14));
  showDiagnosis(st.diagnosis);
  if (st.span && isFinite(st.span.first_t_s) && st.span.first_t_s !== null) {
    state.span = [st.span.first_t_s, st.span.last_t_s];
  }
}

function showDiagnosis(d) {
  const box = $('diagnosis');
  box.textContent = '';
  if (!d) { box.textContent = 'none stored (auger serve --diagnosis FILE)'; return; }
  if (d.error) { box.textContent = d.path + ': ' + d.error; return; }
  const head = document.createElement('div');
  head.innerHTML = '';
  const cause = document.createElement('b'); cause.id = 'diagnosis-cause'; cause.textContent = d.cause || 'none';
  head.append('cause: ', cause);
  box.appendChild(head);
  for (const e of (d.effects || [])) {
    const div = document.createElement('div');
    const ps = Object.entries(e.params || {}).map(([k, v]) => `${k} = ${Number(v).toPrecision(3)}`).join(', ');
    div.textContent = `${e.name}${ps ? ' (' + ps + ')' : ''}: ${e.evidence || ''}`;
    box.appendChild(div);
  }
  const h = d.holdout;
  if (h) {
    const div = document.createElement('div'); div.className = 'sub';
    const gain = (b, a) => (isFinite(b) && isFinite(a) && b > 0 ? ` (${(100 * (1 - a / b)).toFixed(0)} % less)` : '');
    div.textContent = `extended model on the held-out ${Math.round((h.fraction || 0) * 100)} %: ` +
      `Q rmse ${fmt(h.Q_rmse_before_tph, 3)} \u2192 ${fmt(h.Q_rmse_after_tph, 3)} t/h${gain(h.Q_rmse_before_tph, h.Q_rmse_after_tph)}, ` +
      `P rmse ${fmt(h.P_rmse_before_kW, 3)} \u2192 ${fmt(h.P_rmse_after_kW, 3)} kW${gain(h.P_rmse_before_kW, h.P_rmse_after_kW)}`;
    box.appendChild(div);
  }
}

// ---- plots ------------------------------------------------------------------------------
function buildPlots() {
  const host = $('plots');
  for (const p of PLOTS) {
    const div = document.createElement('div');
    div.className = 'plot'; div.id = 'plot-' + p.id;
    const title = document.createElement('div'); title.className = 'title'; title.textContent = p.title;
    const legend = document.createElement('div'); legend.className = 'legend';
    for (const [cls, text] of p.legend) {
      const s = document.createElement('span'); const i = document.createElement('i');
      i.style.background = cls === 'meas' ? 'var(--meas)' : cls === 'pred' ? 'var(--pred)' : cls === 'sugg' ? 'var(--sugg)' : 'var(--band)';
      if (cls === 'band') i.style.height = '8px';
      s.append(i, text); legend.appendChild(s);
    }
    const svg = el('svg', { 'data-plot': p.id });
    div.append(svg, title, legend);
    host.appendChild(div);
    attachZoom(svg);
  }
}

function seriesOf(name) {
  const s = state.data && state.data.series[name];
  return s ? s : { t: [], v: [], points: 0 };
}

// Path through the points; a null value or a jump in time longer than `gap` breaks the line.
function pathOf(ser, x, y, gap) {
  let d = '', pen = false, lastT = -Infinity, n = 0;
  for (let i = 0; i < ser.t.length; ++i) {
    const v = ser.v[i], t = ser.t[i];
    if (v === null || !isFinite(v)) { pen = false; continue; }
    if (t - lastT > gap) pen = false;
    d += (pen ? 'L' : 'M') + x(t).toFixed(1) + ' ' + y(v).toFixed(1);
    pen = true; lastT = t; ++n;
  }
  return { d, n };
}

function niceTicks(lo, hi, count) {
  const span = hi - lo || 1;
  const step0 = span / count, mag = Math.pow(10, Math.floor(Math.log10(step0)));
  const step = [1, 2, 5, 10].map((m) => m * mag).find((s) => s >= step0) || step0;
  const out = [];
  for (let v = Math.ceil(lo / step) * step; v <= hi + 1e-9 * span; v += step) out.push(v);
  return { ticks: out, step };
}

function timeTicks(lo, hi, count) {
  const steps = [1, 2, 5, 10, 15, 30, 60, 120, 300, 600, 900, 1800, 3600, 7200, 10800, 21600, 43200, 86400];
  const step = steps.find((s) => (hi - lo) / s <= count) || 86400 * Math.ceil((hi - lo) / count / 86400);
  const out = [];
  for (let t = Math.ceil(lo / step) * step; t <= hi; t += step) out.push(t);
  return out;
}

function render() {
  if (!state.view) return;
  const [from, to] = state.view;
  const bands = (state.status && state.status.bands) || {};
  const gap = state.data ? Math.max(3 * (state.data.bucket_s || 0), 5 * Number((state.status && state.status.plant.sample_period_s) || 0.1), 1) : 1;
  let totalPoints = 0;
  for (const p of PLOTS) {
    const svg = document.querySelector(`svg[data-plot="${p.id}"]`);
    const W = svg.clientWidth || 900, H = svg.clientHeight || 218;
    svg.setAttribute('viewBox', `0 0 ${W} ${H}`);
    svg.textContent = '';
    const x0 = MARGIN.left, x1 = W - MARGIN.right, y0 = H - MARGIN.bottom, y1 = MARGIN.top;
    const names = [p.meas, p.pred, p.sugg].filter(Boolean);
    const band = p.band ? bands[p.band] : null;
    let lo = Infinity, hi = -Infinity;
    for (const n of names) {
      const s = seriesOf(n);
      for (let i = 0; i < s.v.length; ++i) {
        const v = s.v[i];
        if (v === null || !isFinite(v)) continue;
        const extra = n === p.pred && band ? band : 0;
        lo = Math.min(lo, v - extra); hi = Math.max(hi, v + extra);
      }
    }
    if (!isFinite(lo)) { lo = 0; hi = 1; }
    if (hi - lo < 1e-9) { lo -= 0.5; hi += 0.5; }
    const pad = 0.06 * (hi - lo); lo -= pad; hi += pad;
    const x = (t) => x0 + (t - from) / (to - from || 1) * (x1 - x0);
    const y = (v) => y0 - (v - lo) / (hi - lo) * (y0 - y1);
    const clip = 'clip-' + p.id;
    const defs = el('defs', {}, svg);
    const cp = el('clipPath', { id: clip }, defs);
    el('rect', { x: x0, y: y1, width: x1 - x0, height: y0 - y1 }, cp);
    const grid = el('g', { class: 'grid' }, svg), axis = el('g', { class: 'axis' }, svg);
    const yt = niceTicks(lo, hi, 4);
    for (const v of yt.ticks) {
      el('line', { x1: x0, x2: x1, y1: y(v), y2: y(v) }, grid);
      const tx = el('text', { x: x0 - 6, y: y(v) + 4, 'text-anchor': 'end' }, axis);
      tx.textContent = Math.abs(yt.step) < 1 ? v.toFixed(Math.min(3, Math.ceil(-Math.log10(yt.step)))) : v.toFixed(0);
    }
    const tt = timeTicks(from, to, Math.max(2, Math.floor((x1 - x0) / 110)));
    tt.forEach((t, i) => {
      el('line', { x1: x(t), x2: x(t), y1: y1, y2: y0 }, grid);
      const tx = el('text', { x: x(t), y: H - 6, 'text-anchor': 'middle' }, axis);
      tx.textContent = utc(t, i === 0 && to - from > 86400);
    });
    el('rect', { x: x0, y: y1, width: x1 - x0, height: y0 - y1, fill: 'none', stroke: '#d9dce1' }, svg);
    const g = el('g', { 'clip-path': `url(#${clip})` }, svg);
    if (p.pred && band > 0) {
      const s = seriesOf(p.pred);
      let up = '', down = '';
      const segs = [];
      let cur = [];
      for (let i = 0; i < s.t.length; ++i) {
        const v = s.v[i];
        if (v === null || !isFinite(v) || (cur.length && s.t[i] - cur[cur.length - 1][0] > gap)) { if (cur.length) segs.push(cur); cur = []; }
        if (v !== null && isFinite(v)) cur.push([s.t[i], v]);
      }
      if (cur.length) segs.push(cur);
      let d = '';
      for (const seg of segs) {
        up = seg.map(([t, v], i) => (i ? 'L' : 'M') + x(t).toFixed(1) + ' ' + y(v + band).toFixed(1)).join('');
        down = seg.slice().reverse().map(([t, v]) => 'L' + x(t).toFixed(1) + ' ' + y(v - band).toFixed(1)).join('');
        d += up + down + 'Z';
      }
      el('path', { class: 'band', d, 'data-band': p.band, 'data-width': band }, g);
    }
    for (const n of names) {
      const cls = n === p.meas ? 'meas' : n === p.pred ? 'pred' : 'sugg';
      const path = pathOf(seriesOf(n), x, y, gap);
      el('path', { class: 'series ' + cls, d: path.d, 'data-series': n, 'data-points': path.n }, g);
      totalPoints += path.n;
    }
    for (const e of state.events) {
      if (e.t_s < from || e.t_s > to) continue;
      const c = kindClass(e.kind);
      const line = el('line', { class: 'event ' + c, x1: x(e.t_s), x2: x(e.t_s), y1: y1, y2: y0 }, g);
      const tip = el('title', {}, line); tip.textContent = `${utc(e.t_s)} ${e.kind}: ${e.detail}`;
      if (p === PLOTS[0]) {
        const m = el('path', { class: 'event-mark ' + c, d: `M${x(e.t_s) - 4} ${y1 - 9}L${x(e.t_s) + 4} ${y1 - 9}L${x(e.t_s)} ${y1 - 2}Z`, 'data-event': e.kind }, svg);
        const mt = el('title', {}, m); mt.textContent = tip.textContent;
      }
    }
  }
  $('range-text').textContent = `${utc(from, true)} \u2013 ${utc(to, true)} UTC (${fmtSpan(to - from)})`;
  $('range-points').textContent = state.data ? `; ${state.data.rows} samples, ${totalPoints} points drawn` : '';
  renderEventTable();
  state.renders += 1;
  document.body.dataset.renders = String(state.renders);
}

function fmtSpan(s) {
  if (s < 120) return s.toFixed(0) + ' s';
  if (s < 7200) return (s / 60).toFixed(1) + ' min';
  if (s < 172800) return (s / 3600).toFixed(1) + ' h';
  return (s / 86400).toFixed(1) + ' days';
}

function renderEventTable() {
  const body = document.querySelector('#event-table tbody');
  body.textContent = '';
  const [from, to] = state.view;
  const shown = state.events.filter((e) => e.t_s >= from && e.t_s <= to).slice(-30).reverse();
  for (const e of shown) {
    const tr = document.createElement('tr');
    for (const text of [utc(e.t_s, true), e.kind, e.detail]) {
      const td = document.createElement('td'); td.textContent = text; tr.appendChild(td);
    }
    body.appendChild(tr);
  }
}

// ---- zoom and ranges ----------------------------------------------------------------------
function plotX(svg, clientX) {
  const r = svg.getBoundingClientRect();
  const W = r.width, x0 = MARGIN.left, x1 = W - MARGIN.right;
  const f = Math.min(1, Math.max(0, (clientX - r.left - x0) / (x1 - x0)));
  return state.view[0] + f * (state.view[1] - state.view[0]);
}

function setView(from, to, follow) {
  if (!state.span) return;
  const minSpan = 5;
  if (to - from < minSpan) { const c = (from + to) / 2; from = c - minSpan / 2; to = c + minSpan / 2; }
  state.view = [from, to];
  if (follow !== undefined) { state.follow = follow; $('follow').checked = follow; }
  render();
  scheduleFetch();
}

function attachZoom(svg) {
  let start = null, brush = null;
  svg.addEventListener('mousedown', (ev) => {
    if (!state.view) return;
    start = ev.clientX;
    brush = el('rect', { class: 'brush', x: ev.offsetX, y: MARGIN.top, width: 0, height: svg.clientHeight - MARGIN.top - MARGIN.bottom }, svg);
    ev.preventDefault();
  });
  window.addEventListener('mousemove', (ev) => {
    if (start === null || !brush) return;
    const r = svg.getBoundingClientRect();
    const a = Math.min(start, ev.clientX) - r.left, b = Math.max(start, ev.clientX) - r.left;
    brush.setAttribute('x', a); brush.setAttribute('width', b - a);
  });
  window.addEventListener('mouseup', (ev) => {
    if (start === null) return;
    const a = plotX(svg, Math.min(start, ev.clientX)), b = plotX(svg, Math.max(start, ev.clientX));
    const moved = Math.abs(ev.clientX - start) > 4;
    start = null;
    if (brush) { brush.remove(); brush = null; }
    if (moved) setView(a, b, false);
  });
  svg.addEventListener('wheel', (ev) => {
    if (!state.view) return;
    ev.preventDefault();
    const c = plotX(svg, ev.clientX), k = ev.deltaY > 0 ? 1.25 : 0.8;
    setView(c - (c - state.view[0]) * k, c + (state.view[1] - c) * k, false);
  }, { passive: false });
  svg.addEventListener('dblclick', () => showAll());
}

function showAll() { if (state.span) setView(state.span[0], state.span[1], false); }

function showLast(seconds) {
  if (!state.span) return;
  setView(state.span[1] - seconds, state.span[1], true);
}

function scheduleFetch() {
  clearTimeout(state.fetchTimer);
  state.fetchTimer = setTimeout(fetchView, 120);
}

async function fetchView() {
  if (!state.view) return;
  const seq = ++state.fetchSeq;
  const [from, to] = state.view;
  const width = document.querySelector('svg[data-plot]').clientWidth || 900;
  const maxPoints = Math.max(200, Math.min(4000, Math.round(width * 2)));
  try {
    const [samples, events] = await Promise.all([
      getJson(`/api/samples?from=${from.toFixed(3)}&to=${to.toFixed(3)}&max_points=${maxPoints}`),
      getJson(`/api/events?from=${from.toFixed(3)}&to=${to.toFixed(3)}&limit=2000`),
    ]);
    if (seq !== state.fetchSeq) return;
    // Times come relative to t0_s, to keep the answer short; make them absolute once here.
    for (const k in samples.series) samples.series[k].t = samples.series[k].t.map((t) => t + samples.t0_s);
    state.data = samples;
    state.events = events.events;
    render();
    document.body.dataset.ready = '1';
  } catch (err) {
    $('range-points').textContent = '; ' + err.message;
  }
}

// ---- live ------------------------------------------------------------------------------
function onSamples(msg) {
  const cols = msg.columns, rows = msg.rows;
  if (!rows.length) return;
  const last = rows[rows.length - 1][0];
  if (state.span) state.span[1] = Math.max(state.span[1], last);
  else state.span = [rows[0][0], last];
  if (!state.follow || !state.view || !state.data) return;
  // Append the new rows to the series in view and slide the window; a full fetch now and then
  // brings back the downsampled shape.
  for (let c = 1; c < cols.length; ++c) {
    const s = state.data.series[cols[c]];
    if (!s) continue;
    for (const r of rows) { s.t.push(r[0]); s.v.push(r[c]); }
  }
  const width = state.view[1] - state.view[0];
  state.view = [last - width, last];
  render();
  if (++state.liveAppends % 60 === 0) scheduleFetch();
}

function connectStream() {
  if (params.get('stream') === '0') { $('stream-state').textContent = 'stream: off'; return; }
  const es = new EventSource('/api/stream');
  state.liveAppends = 0;
  state.streamSamples = 0;
  // ?stream_close_after=N closes the stream after N sample messages (a headless browser's
  // virtual clock stands still while a request is open).
  const closeAfter = Number(params.get('stream_close_after') || 0);
  es.onopen = () => { $('stream-state').textContent = 'stream: live'; $('stream-state').className = 'pill ok'; };
  es.onerror = () => { $('stream-state').textContent = 'stream: reconnecting'; $('stream-state').className = 'pill bad'; };
  es.addEventListener('samples', (ev) => {
    onSamples(JSON.parse(ev.data));
    state.streamSamples += 1;
    document.body.dataset.streamSamples = String(state.streamSamples);
    if (closeAfter && state.streamSamples >= closeAfter) {
      es.close();
      $('stream-state').textContent = `stream: closed after ${state.streamSamples} messages`;
    }
  });
  es.addEventListener('events', (ev) => {
    const msg = JSON.parse(ev.data);
    for (const e of msg.events) state.events.push(e);
    if (state.view) render();
  });
  es.addEventListener('status', (ev) => showStatus(JSON.parse(ev.data)));
}

async function main() {
  buildPlots();
  document.querySelectorAll('button[data-range]').forEach((b) => b.addEventListener('click', () => {
    const r = b.dataset.range;
    if (r === 'all') showAll(); else showLast(Number(r));
  }));
  $('pan-left').addEventListener('click', () => { const w = state.view[1] - state.view[0]; setView(state.view[0] - w / 2, state.view[1] - w / 2, false); });
  $('pan-right').addEventListener('click', () => { const w = state.view[1] - state.view[0]; setView(state.view[0] + w / 2, state.view[1] + w / 2, false); });
  $('zoom-out').addEventListener('click', () => { const w = state.view[1] - state.view[0], c = (state.view[0] + state.view[1]) / 2; setView(c - w, c + w, false); });
  $('follow').addEventListener('change', (ev) => { if (ev.target.checked) showLast(state.view ? state.view[1] - state.view[0] : 300); else state.follow = false; });
  window.addEventListener('resize', () => { render(); scheduleFetch(); });
  try {
    showStatus(await getJson('/api/status'));
  } catch (err) {
    $('plant-name').textContent = 'auger: ' + err.message;
    return;
  }
  const from = Number(params.get('from')), to = Number(params.get('to'));
  if (params.has('from') && params.has('to') && to > from) setView(from, to, false);
  else if (params.has('last')) showLast(Number(params.get('last')));
  else showAll();
  if (!state.span) { document.body.dataset.ready = '1'; }
  connectStream();
}

main();
