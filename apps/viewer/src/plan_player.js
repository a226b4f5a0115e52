// cfplan view: what A shows (a pose with its CF, whose PCs are highlighted on both parts) and
// the plan player: a slider over the plan's frames (its waypoints), play/pause, the CF of the
// current frame and the plan's CF sequence with the current CF marked.
'use strict';
(function (V) {
  // Puts A at `pose` and shows `cf` (text, "" for no contact): label, PC list, highlights.
  function makePoseView(partA, partB) {
    const label = document.getElementById('cf-label');
    const list = document.getElementById('pcs');
    const heading = document.getElementById('pose-heading');
    let current = { cf: '', pose: null, pcs: [] };

    function show(pose, cf, title) {
      const matrix = V.poseMatrix(pose);
      matrix.decompose(partA.group.position, partA.group.quaternion, partA.group.scale);
      partA.group.updateMatrixWorld(true);
      const pcs = V.parseCf(cf);
      partA.setHighlight(pcs.map((pc) => pc.a));
      partB.setHighlight(pcs.map((pc) => pc.b));
      heading.textContent = title;
      label.textContent = cf === '' ? '(no contact)' : cf;
      list.replaceChildren(...pcs.map((pc) => {
        const span = document.createElement('span');
        span.className = 'pc';
        span.textContent = V.pcType(pc) + ' ' + pc.text;
        return span;
      }));
      current = { cf, pose: pose.slice(), pcs };
    }

    return { show, current: () => current };
  }

  // The player of `plan` ({frames: [{cf, pose}], cf_sequence, file}) driving `poseView`.
  function makePlanPlayer(plan, poseView, framesPerSecond) {
    const panel = document.getElementById('plan-panel');
    const slider = document.getElementById('frame');
    const button = document.getElementById('play');
    const frameLabel = document.getElementById('frame-label');
    const sequence = document.getElementById('cf-sequence');
    panel.hidden = false;
    document.getElementById('plan-file').textContent = plan.file;
    slider.max = String(plan.frames.length - 1);
    const items = plan.cf_sequence.map((cf) => {
      const li = document.createElement('li');
      li.textContent = cf === '' ? '(free space)' : cf;
      li.dataset.cf = cf;
      return li;
    });
    sequence.replaceChildren(...items);

    let frame = 0;
    let playing = false;
    let last = 0;
    let carry = 0;

    function setFrame(i) {
      frame = Math.max(0, Math.min(plan.frames.length - 1, Math.round(i)));
      const f = plan.frames[frame];
      slider.value = String(frame);
      frameLabel.textContent = 'frame ' + (frame + 1) + ' of ' + plan.frames.length;
      poseView.show(f.pose, f.cf, 'A in the plan');
      let marked = false;
      for (const li of items) {
        const here = !marked && li.dataset.cf === f.cf;
        li.classList.toggle('current', here);
        marked = marked || here;
      }
    }

    function setPlaying(on) {
      playing = on;
      button.textContent = on ? 'Pause' : 'Play';
      last = performance.now();
      carry = 0;
      if (on && frame >= plan.frames.length - 1) setFrame(0);
    }

    // Called once per animation frame: advances at framesPerSecond while playing.
    function tick(now) {
      if (!playing) return;
      carry += ((now - last) / 1000) * framesPerSecond;
      last = now;
      const steps = Math.floor(carry);
      if (steps > 0) {
        carry -= steps;
        setFrame(frame + steps);
        if (frame >= plan.frames.length - 1) setPlaying(false);
      }
    }

    slider.addEventListener('input', () => {
      setPlaying(false);
      setFrame(Number(slider.value));
    });
    button.addEventListener('click', () => setPlaying(!playing));
    setFrame(0);
    return {
      setFrame, setPlaying, tick, frameCount: plan.frames.length,
      frame: () => frame, playing: () => playing,
    };
  }

  V.makePoseView = makePoseView;
  V.makePlanPlayer = makePlanPlayer;
})(CfplanView);
