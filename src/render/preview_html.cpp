#include "render/preview_html.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "armlint/float_format.hpp"
#include "render/markup.hpp"

namespace armlint::render {

namespace {

constexpr const char* kPageCss = R"(
body{margin:0;font:14px/1.4 system-ui,sans-serif;color:#222;background:#e9e6e0}
main{max-width:980px;margin:0 auto;padding:16px}
h1{font-size:17px;margin:0 0 4px;word-break:break-all}
.notes{margin:0 0 10px;padding-left:18px;color:#555;font-size:13px}
#player{display:inline-block;min-width:420px}
#stage{background:#f4f2ee;border:1px solid #c9c3b8;border-radius:6px;display:inline-block}
#stage svg{display:block}
.controls{display:flex;gap:10px;align-items:center;margin:10px 0 4px;flex-wrap:wrap}
#time{display:block;width:100%;margin:6px 0 0}
button{font:inherit;padding:3px 14px;min-width:72px}
output{font-variant-numeric:tabular-nums;min-width:150px}
.timeline{position:relative;height:38px;margin:0 8px 8px;border-top:2px solid #8a8274}
.timeline .event{position:absolute;top:0;transform:translateX(-1px);border-left:2px solid #c0392b;
  height:12px;padding:12px 0 0 3px;font-size:12px;color:#c0392b;white-space:nowrap}
.timeline .seam{position:absolute;top:-2px;font-size:11px;color:#6b6458}
.legend{list-style:none;padding:0;display:flex;gap:14px;flex-wrap:wrap;font-size:13px}
.legend span{display:inline-block;width:12px;height:12px;margin-right:5px;vertical-align:-1px}
.legend .note{flex-basis:100%;color:#6b5a2e}
)";

// Shows one frame at a time by cloning its template into the stage; the slider, the clip
// selector, play/pause and the URL hash (#clip=NAME&t=T, for screenshots) drive it.
constexpr const char* kPageScript = R"(
(function () {
  const stage = document.getElementById('stage');
  const slider = document.getElementById('time');
  const select = document.getElementById('clip');
  const play = document.getElementById('play');
  const readout = document.getElementById('readout');
  const frames = [];
  for (const t of document.querySelectorAll('template[data-clip]')) {
    const c = Number(t.dataset.clip);
    (frames[c] = frames[c] || [])[Number(t.dataset.frame)] = t;
  }
  let clip = 0, frame = 0, playing = false, started = 0, startFrame = 0;
  const cycleMs = 2000;
  function show() {
    const list = frames[clip];
    const template = list[frame];
    stage.replaceChildren(template.content.cloneNode(true));
    slider.max = String(list.length - 1);
    slider.value = String(frame);
    readout.textContent = 't = ' + template.dataset.t + '  (frame ' + (frame + 1) + '/' + list.length + ')';
    for (const line of document.querySelectorAll('.timeline')) {
      line.hidden = Number(line.dataset.clip) !== clip;
    }
  }
  function tick(now) {
    if (!playing) return;
    const list = frames[clip];
    const steps = Math.floor((now - started) / (cycleMs / list.length));
    const next = (startFrame + steps) % list.length;
    if (next !== frame) { frame = next; show(); }
    requestAnimationFrame(tick);
  }
  function setPlaying(on) {
    playing = on;
    play.textContent = on ? 'Pause' : 'Play';
    play.setAttribute('aria-pressed', String(on));
    if (on) { started = performance.now(); startFrame = frame; requestAnimationFrame(tick); }
  }
  slider.addEventListener('input', () => { frame = Number(slider.value); setPlaying(false); show(); });
  select.addEventListener('change', () => { clip = Number(select.value); frame = 0; show(); if (playing) setPlaying(true); });
  play.addEventListener('click', () => setPlaying(!playing));
  document.addEventListener('keydown', (e) => {
    if (e.target === select) return;
    if (e.key === ' ') { e.preventDefault(); setPlaying(!playing); }
    const n = frames[clip].length;
    if (e.key === 'ArrowRight') { frame = (frame + 1) % n; setPlaying(false); show(); }
    if (e.key === 'ArrowLeft') { frame = (frame + n - 1) % n; setPlaying(false); show(); }
  });
  const hash = new URLSearchParams(location.hash.slice(1));
  if (hash.has('clip')) {
    for (const o of select.options) if (o.dataset.name === hash.get('clip')) clip = Number(o.value);
    select.value = String(clip);
  }
  if (hash.has('t')) {
    const t = Number(hash.get('t')), n = frames[clip].length;
    frame = ((Math.round(t * n) % n) + n) % n;
  }
  show();
})();
)";

void render_controls(std::string& out, const HtmlPreview& page) {
    out += R"(<div class="controls"><label>clip <select id="clip">)";
    for (std::size_t c = 0; c < page.clips.size(); ++c) {
        const HtmlClip& clip = page.clips[c];
        const std::string name = escape_markup(clip.name);
        out += fmt::format(R"(<option value="{}" data-name="{}">{}{}</option>)", c, name,
                           clip.name.empty() ? "(rest pose)" : name,
                           clip.name.empty() ? ""
                           : clip.loop       ? " (loops)"
                                             : " (plays once)");
    }
    // The slider and the timeline below it share one width, so that an event marker sits
    // under the slider position of its time (the inset is half the slider's thumb).
    out += R"(</select></label><button id="play" type="button" aria-pressed="false">Play</button>)"
           R"(<output id="readout"></output></div><input id="time" type="range" min="0" )"
           R"(max="0" step="1" value="0" aria-label="time">)";
}

// The clip's events where they fire, and what happens at t = 1 (time wraps for every clip).
void render_timelines(std::string& out, const HtmlPreview& page) {
    for (std::size_t c = 0; c < page.clips.size(); ++c) {
        const HtmlClip& clip = page.clips[c];
        out +=
            fmt::format(R"(<div class="timeline" data-clip="{}"{}>)", c, c == 0 ? "" : " hidden");
        // The slider's thumb is at k / (n - 1) of its width for frame k, t = k / n.
        const double n = static_cast<double>(clip.times.size());
        const double stretch = n > 1 ? n / (n - 1) : 1;
        for (const StoredEvent& event : clip.events) {
            const bool on_line = std::isfinite(event.time) && event.time >= 0 && event.time <= 1;
            out +=
                fmt::format(R"(<span class="event" data-event="{}" data-time="{}" )"
                            R"(style="left:{}%">{}{}</span>)",
                            escape_markup(event.text), format_float(event.time),
                            on_line ? number(std::min(100.0, event.time * stretch * 100), 3) : "0",
                            escape_markup(event.text),
                            on_line ? "" : " (t = " + format_float(event.time) + ")");
        }
        out += fmt::format(R"(<span class="seam" style="right:0">{}</span></div>)",
                           clip.loop ? "t = 1: loops to 0" : "t = 1: wraps to sample 0 too");
    }
}

void render_legend(std::string& out, const PreviewStyle& style) {
    out += R"(<ul class="legend">)";
    for (const LegendEntry& entry : style.legend) {
        out += fmt::format(R"(<li><span style="background:{}"></span>{}</li>)", entry.colour,
                           escape_markup(entry.label));
    }
    for (const std::string& note : style.legend_notes)
        out += R"(<li class="note">)" + escape_markup(note) + "</li>";
    out += "</ul>";
}

}  // namespace

std::string render_preview_html(const PreviewStyle& style, const HtmlPreview& page) {
    std::string out = fmt::format(
        "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">"
        "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src "
        "data:; style-src 'unsafe-inline'; script-src 'unsafe-inline'\">"
        "<title>armlint preview: {0}</title><style>{1}{2}</style></head><body><main>"
        "<h1>{0}</h1>",
        escape_markup(page.title), kPageCss, preview_css());
    out += R"(<ul class="notes">)";
    for (const std::string& note : page.notes)
        out += "<li>" + escape_markup(note) + "</li>";
    out += "</ul>";
    out += R"(<svg width="0" height="0" style="position:absolute" aria-hidden="true"><defs>)" +
           texture_defs(style) + "</defs></svg>";
    out += R"(<div id="player"><div id="stage"></div>)";
    render_controls(out, page);
    render_timelines(out, page);
    out += "</div>";
    render_legend(out, style);
    for (std::size_t c = 0; c < page.clips.size(); ++c) {
        const HtmlClip& clip = page.clips[c];
        PreviewStyle clip_style = style;
        for (std::size_t i = 0; i < clip.greyed.size() && i < clip_style.elements.size(); ++i)
            clip_style.elements[i].greyed = clip.greyed[i];
        for (std::size_t f = 0; f < clip.frames.size(); ++f) {
            out += fmt::format(R"(<template data-clip="{}" data-frame="{}" data-t="{}">)", c, f,
                               format_float(clip.times[f]));
            out +=
                render_preview_frame(clip_style, clip.frames[f], {clip.name, clip.times[f]}, false);
            out += "</template>\n";
        }
    }
    return out + "<script>" + kPageScript + "</script></main></body></html>\n";
}

}  // namespace armlint::render
