// The log of applied events and commands, newest first, as the run reported them.

export class EventList {
  constructor(list, limit = 200) {
    this.list = list;
    this.limit = limit;
  }

  clear() {
    this.list.replaceChildren();
  }

  add(e) {
    const item = document.createElement('li');
    item.className = `event ${e.kind}`;
    const time = e.t == null ? '' : `t = ${Number(e.t).toFixed(3)} s: `;
    item.textContent = `${time}${e.text}`;
    this.list.prepend(item);
    while (this.list.children.length > this.limit) this.list.lastElementChild.remove();
  }
}
