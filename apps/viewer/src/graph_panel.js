// cfplan view: the contact-state graph as a 2-D layout (cytoscape.js, breadth-first from the
// goal CFs, the way the generator grows it), nodes coloured by their dofs; a click on a CF puts
// A at that CF's seed and highlights its PCs.
'use strict';
(function (V) {
  function makeGraphPanel(graph, onSelect) {
    const panel = document.getElementById('graph-panel');
    panel.hidden = false;
    document.getElementById('graph-file').textContent = graph.file;
    const elements = [];
    graph.nodes.forEach((n, i) => {
      elements.push({ group: 'nodes', data: {
        id: 'n' + i, index: i, label: n.types + ' (' + n.dof[0] + ')', colour: V.dofColour(n.dof[0]),
        border: n.goal ? '#111111' : '#ffffff', borderWidth: n.goal ? 3 : 1 } });
    });
    graph.edges.forEach((e, i) => {
      elements.push({ group: 'edges', data: { id: 'e' + i, source: 'n' + e[0], target: 'n' + e[1],
        kind: e[2] } });
    });
    const roots = graph.nodes.map((n, i) => (n.goal ? '#n' + i : null)).filter(Boolean).join(', ');
    const cy = CfplanVendor.cytoscape({
      container: document.getElementById('graph'),
      elements,
      style: [
        { selector: 'node', style: {
          'background-color': 'data(colour)', 'border-color': 'data(border)',
          'border-width': 'data(borderWidth)', width: 16, height: 16,
          label: graph.nodes.length <= 60 ? 'data(label)' : '', 'font-size': 7,
          'text-valign': 'bottom', 'text-margin-y': 2, color: '#394055' } },
        { selector: 'edge', style: { width: 1, 'line-color': '#aab0bf',
          'line-style': 'solid' } },
        { selector: 'edge[kind = "replace"]', style: { 'line-style': 'dashed' } },
        { selector: 'node:selected', style: { 'border-color': '#ff3d00', 'border-width': 4 } },
      ],
      layout: { name: 'breadthfirst', roots: roots || undefined, directed: false,
        spacingFactor: 0.9, animate: false },
      wheelSensitivity: 0.3,
      autounselectify: false,
      boxSelectionEnabled: false,
    });
    let selected = -1;

    function select(i) {
      selected = i;
      cy.nodes().unselect();
      cy.$('#n' + i).select();
      const n = graph.nodes[i];
      document.getElementById('graph-info').textContent = 'CF ' + i + ': ' + (n.types || 'free') +
        ', dof ' + n.dof[0] + ' (' + n.dof[1] + 't ' + n.dof[2] + 'r)' + (n.goal ? ', goal' : '');
      onSelect(n, i);
    }
    cy.on('tap', 'node', (event) => select(event.target.data('index')));

    const legend = document.getElementById('graph-legend');
    const dofs = [...new Set(graph.nodes.map((n) => n.dof[0]))].sort((a, b) => a - b);
    legend.replaceChildren(...dofs.map((d) => {
      const span = document.createElement('span');
      const dot = document.createElement('i');
      dot.style.background = V.dofColour(d);
      span.append(dot, 'dof ' + d);
      return span;
    }));

    // Emits a real tap on node i (as a click does), for the test hook.
    function tapNode(i) {
      cy.$('#n' + i).emit('tap');
      return selected;
    }

    // Page coordinates of node i's centre (where a click selects it).
    function nodeOnPage(i) {
      const rect = cy.container().getBoundingClientRect();
      const p = cy.$('#n' + i).renderedPosition();
      return [rect.left + p.x, rect.top + p.y];
    }

    return { cy, select, tapNode, nodeOnPage, nodeCount: () => cy.nodes().length,
      edgeCount: () => cy.edges().length, selected: () => selected };
  }

  V.makeGraphPanel = makeGraphPanel;
})(CfplanView);
