// tests/gcode/toolpath.js PROGRAM: runs the npm package gcode-toolpath
// (cncjs) over a G-code program and prints every move it makes as
// "R|F x y z tool" (rapid or feed, end point in mm, the tool selected).
// gcode-toolpath ignores canned cycles, so programs for it must not use them.
// It has no machine frame either: moves in machine coordinates (G53, and G30
// to the stored position) are turned into work moves first, on the machine
// of tests/gcode/machine.var that rs274 runs: work X0 Y0 Z0 at machine
// -300, -200, -60 mm, the G30 position at machine -50, -20, -1 mm.
'use strict';
const fs = require('fs');
const path = require('path');
const dir = process.env.GCODE_TOOLPATH_DIR ||
	path.join(__dirname, '..', '..', 'build', 'tools', 'node', 'node_modules');
const Toolpath = require(path.join(dir, 'gcode-toolpath'));
const offset = { X: 300, Y: 200, Z: 60 };      // mm, work = machine + offset
const g30 = { X: -50, Y: -20, Z: -1 };          // mm, machine

let inch = false;
const fmt = (mm) => (inch ? mm / 25.4 : mm).toFixed(6);
const rewritten = fs.readFileSync(process.argv[2], 'utf8').split('\n').map((line) => {
	const code = line.replace(/\(.*?\)/g, '').replace(/;.*/, '').toUpperCase();
	if (/G20\b/.test(code)) inch = true;
	if (/G21\b/.test(code)) inch = false;
	if (/G53\b/.test(code)) {
		const words = [];
		for (const m of code.matchAll(/([XYZ])\s*(-?[0-9.]+)/g)) {
			const mm = parseFloat(m[2]) * (inch ? 25.4 : 1);
			words.push(m[1] + fmt(mm + offset[m[1]]));
		}
		return 'G90 G0 ' + words.join(' ');
	}
	if (/G30\b/.test(code) && !/G30\.1/.test(code)) {
		// G91 G30 Z0: only Z to the stored height; G30 alone: every axis
		const axes = /[XYZ]/.test(code) ? [...code.matchAll(/([XYZ])/g)].map((m) => m[1]) : ['X', 'Y', 'Z'];
		return 'G90 G0 ' + axes.map((a) => a + fmt(g30[a] + offset[a])).join(' ');
	}
	return line;
}).join('\n');

const lines = [];
const toolpath = new Toolpath({
	addLine: (modal, from, to) => {
		const kind = modal.motion === 'G0' ? 'R' : modal.motion === 'G1' ? 'F' : '?';
		lines.push(`${kind} ${to.x} ${to.y} ${to.z} ${modal.tool}`);
	},
	addArcCurve: () => { lines.push('? arc'); }
});
toolpath.loadFromStringSync(rewritten);
process.stdout.write(lines.join('\n') + (lines.length ? '\n' : ''));
